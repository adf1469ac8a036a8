#include "core/islands/in_process_link.hpp"

namespace gnp {

in_process_hub::in_process_hub(std::size_t count, std::chrono::duration<double> timeout)
    : m_count(count), m_timeout(timeout), m_slots(count) {}

std::vector<std::string> in_process_hub::all_gather(std::size_t index, const std::string& mine) {
  std::unique_lock lock(m_mutex);
  if (m_aborted) throw island_failure(*m_aborted);
  m_slots.at(index) = mine;
  const std::uint64_t round = m_round;
  if (++m_arrived == m_count) {
    m_result = std::move(m_slots);
    m_slots.assign(m_count, {});
    m_arrived = 0;
    ++m_round;
    m_cv.notify_all();
    return m_result;
  }
  const bool done =
      m_cv.wait_for(lock, m_timeout, [&] { return m_round != round || m_aborted.has_value(); });
  // The next round cannot complete before this island joins it, so m_result is still ours.
  if (m_round != round) return m_result;
  if (m_aborted) throw island_failure(*m_aborted);
  (void)done;
  const std::string reason = "island " + std::to_string(index) + ": the other islands did not " +
                             "arrive within " + std::to_string(m_timeout.count()) + " s";
  m_aborted = reason;
  m_cv.notify_all();
  throw island_failure(reason);
}

void in_process_hub::abort(const std::string& reason) {
  std::lock_guard lock(m_mutex);
  if (!m_aborted) m_aborted = reason;
  m_cv.notify_all();
}

}  // namespace gnp
