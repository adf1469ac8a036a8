#pragma once
// The in-process transport: K islands on K threads of one process meet at a shared hub.
//
// `in_process_hub` holds one round of contributions at a time; the last island to arrive
// completes the round and wakes the others. `abort` (called when an island's thread fails)
// makes every waiting and later `all_gather` throw `island_failure` with the reason.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

#include "core/islands/island_link.hpp"

namespace gnp {

class in_process_hub {
 public:
  /// `timeout`: how long an island waits for the others in one round.
  in_process_hub(std::size_t count, std::chrono::duration<double> timeout);

  std::size_t count() const noexcept { return m_count; }
  std::vector<std::string> all_gather(std::size_t index, const std::string& mine);
  /// Fails the current and every later round (idempotent: the first reason is kept).
  void abort(const std::string& reason);

 private:
  std::size_t m_count;
  std::chrono::duration<double> m_timeout;
  std::mutex m_mutex;
  std::condition_variable m_cv;
  std::vector<std::string> m_slots, m_result;
  std::size_t m_arrived = 0;
  std::uint64_t m_round = 0;
  std::optional<std::string> m_aborted;
};

/// One island's end of an in_process_hub.
class in_process_link final : public island_link {
 public:
  in_process_link(in_process_hub& hub, std::size_t index) : m_hub(&hub), m_index(index) {}
  std::size_t index() const noexcept override { return m_index; }
  std::size_t count() const noexcept override { return m_hub->count(); }
  std::vector<std::string> all_gather(const std::string& mine) override {
    return m_hub->all_gather(m_index, mine);
  }

 private:
  in_process_hub* m_hub;
  std::size_t m_index;
};

}  // namespace gnp
