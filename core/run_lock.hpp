#pragma once
// The lock of a run directory (or of a compare report): one process at a time makes or continues
// what is in it.
//
// Two `gnp resume` of one directory would both append to stats.csv and overwrite each other's
// checkpoints. The lock is an advisory `flock` on DIR/lock, held for as long as the object
// lives; the kernel drops it when its process ends, however it ends, so the lock of a process
// that died is simply taken by the next one (no stale lock to clean up). The holder writes its
// process id and command into the file, so a refused process can say who holds it. The file
// stays in place: removing it would let a late opener lock an unlinked file while a third
// process locks a new one.

#include <filesystem>
#include <string>

namespace gnp {

class run_lock {
 public:
  /// Takes the lock of `dir`, creating `dir` when needed. Throws input_error naming `dir` when
  /// another process holds it ("is in use by process 123 (gnp resume runs/a) ..."), or when the
  /// directory or its lock file cannot be made.
  run_lock(const std::filesystem::path& dir, const std::string& command);
  ~run_lock();
  run_lock(const run_lock&) = delete;
  run_lock& operator=(const run_lock&) = delete;

 private:
  int m_fd = -1;
};

}  // namespace gnp
