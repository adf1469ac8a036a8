#pragma once
// Parallel loops over independent slots inside a task arena of a fixed thread count.
//
// Each task writes only its own slot, so results never depend on scheduling. An exception in a
// task does not escape from a worker: it is kept for its slot, and after the loop the failure of
// the lowest slot is reported, the same one whatever the thread count.
//
// ThreadSanitizer builds run the same loop on plain std::threads: the Debian oneTBB library is
// not instrumented, so TSan cannot see its synchronisation and would flag every hand-over
// between the task scheduler and the caller. With std::thread the TSan build still checks what
// matters here, that the loop bodies (evaluations, simulations) share no mutable state.

#include <atomic>
#include <cstddef>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

namespace gnp {

/// The failure of one slot of a parallel loop.
class slot_failure : public std::runtime_error {
 public:
  slot_failure(std::size_t slot, const std::string& what)
      : std::runtime_error(what), m_slot(slot) {}
  std::size_t slot() const noexcept { return m_slot; }

 private:
  std::size_t m_slot;
};

class parallel_executor {
 public:
  /// `threads` <= 0 means all hardware threads.
  explicit parallel_executor(int threads);

  int threads() const noexcept { return m_threads; }

  /// Calls f(i) for i in [0, n), in parallel; throws `slot_failure` for the lowest failing i.
  template <class F>
  void for_each(std::size_t n, F&& f) {
    // One thread: the slots in order on the caller's thread. The first failure is the lowest
    // slot's, as in the parallel loop, and neither the arena's hand-over nor the error slots
    // cost anything per generation.
    if (m_threads == 1 || n <= 1) {
      for (std::size_t i = 0; i < n; ++i) {
        try {
          f(i);
        } catch (const std::exception& e) {
          throw slot_failure(i, e.what());
        } catch (...) {
          throw slot_failure(i, "unknown exception");
        }
      }
      return;
    }
    std::vector<std::exception_ptr> errors(n);
#if defined(__SANITIZE_THREAD__)
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
        try {
          f(i);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < m_threads; ++t)
      pool.emplace_back(worker);
    worker();
    for (auto& t : pool)
      t.join();
#else
    m_arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t i = range.begin(); i != range.end(); ++i) {
                            try {
                              f(i);
                            } catch (...) {
                              errors[i] = std::current_exception();
                            }
                          }
                        });
    });
#endif
    for (std::size_t i = 0; i < n; ++i) {
      if (!errors[i]) continue;
      try {
        std::rethrow_exception(errors[i]);
      } catch (const std::exception& e) {
        throw slot_failure(i, e.what());
      } catch (...) {
        throw slot_failure(i, "unknown exception");
      }
    }
  }

 private:
  int m_threads;
  tbb::task_arena m_arena;
};

}  // namespace gnp
