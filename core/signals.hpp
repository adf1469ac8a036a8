#pragma once
// SIGINT and SIGTERM ask a run to stop: the engine finishes the current generation, writes its
// checkpoint and exits with 128 + the signal number, saying how to resume.

namespace gnp {

/// Installs the handlers (idempotent). A second signal of the same kind kills the process as
/// usual, for a user who really wants out now.
void install_stop_handlers();

/// The signal number that asked to stop, or 0.
int stop_signal() noexcept;

/// Clears a pending request (tests run several engines in one process).
void clear_stop_signal() noexcept;

}  // namespace gnp
