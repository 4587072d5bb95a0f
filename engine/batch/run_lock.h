// The lock of a run directory (docs/run_directory.md): an exclusive flock on RUN_DIR/run.lock,
// held for a whole session of `run`, `merge` or `report`, so that two sessions never write one
// directory at once. The kernel releases it when the holder exits, even on kill -9.
#pragma once

#include <string>

namespace photomodel {

inline constexpr const char* kRunLockName = "run.lock";

class RunDirectoryLock {
 public:
  // Creates RUN_DIR/run.lock if needed and locks it without waiting; `purpose` (e.g. "run") is
  // recorded with the pid, host and start time. Throws InputError naming the holder when another
  // session has it, or the file when it cannot be created. With `read_only_ok`, a directory on a
  // read-only file system (which no session can be writing) is accepted without a lock.
  RunDirectoryLock(const std::string& dir, const std::string& purpose, bool read_only_ok = false);
  ~RunDirectoryLock();
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;

  const std::string& dir() const { return dir_; }
  // For a session that created `dir`: if, when the lock is released, the directory holds nothing
  // but the lock file (the session was refused before writing), both are removed.
  void RemoveIfUnused() { remove_if_unused_ = true; }

 private:
  std::string dir_;
  int fd_ = -1;
  bool remove_if_unused_ = false;
};

// A suffix that no other session uses for its temporary files: ".tmp.<pid>".
std::string SessionTempSuffix();

}  // namespace photomodel
