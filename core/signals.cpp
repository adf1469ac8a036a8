#include "core/signals.hpp"

#include <csignal>

namespace gnp {

namespace {
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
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
