#include "core/signals.hpp"

#include <atomic>
#include <csignal>

namespace gnp {

namespace {
// Read by every island and evaluation thread, written by the handler: a lock-free atomic is
// both async-signal-safe and free of data races, which volatile sig_atomic_t is not.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) {
  g_stop_signal.store(sig);
  // Restore the default so that a second signal terminates at once.
  std::signal(sig, SIG_DFL);
}
}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

int stop_signal() noexcept {
  return g_stop_signal;
}

void clear_stop_signal() noexcept {
  g_stop_signal = 0;
}

}  // namespace gnp
