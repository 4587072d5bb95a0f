#include "engine/batch/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "engine/batch/manifest.h"
#include "engine/batch/results_store.h"
#include "engine/error.h"

namespace photomodel {
namespace {

// What the holder wrote: "pid 123 on host h since 2026-...: run". Bounded: the file is ours, but
// a reader must not trust its size.
std::string ReadHolder(int fd) {
  char buffer[512] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
  std::string text = n > 0 ? std::string(buffer, static_cast<size_t>(n)) : std::string();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

// The descriptor still names the file at `path`: a session that created a run directory and was
// refused before writing into it removes the lock file again (RemoveIfUnused), and a lock taken
// on the removed file would protect nothing.
bool StillLinked(int fd, const std::string& path) {
  struct stat held {}, now {};
  return ::fstat(fd, &held) == 0 && ::stat(path.c_str(), &now) == 0 && held.st_dev == now.st_dev &&
         held.st_ino == now.st_ino;
}

}  // namespace

RunDirectoryLock::RunDirectoryLock(const std::string& dir, const std::string& purpose,
                                   bool read_only_ok)
    : dir_(dir) {
  const std::string path = dir + "/" + kRunLockName;
  int lock_error = 0;
  for (int attempt = 0;; ++attempt) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0 && errno == EROFS && read_only_ok) return;
    if (fd_ < 0)
      throw InputError(path, std::string("cannot create the lock file: ") + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      lock_error = errno;
      break;
    }
    if (StillLinked(fd_, path)) break;
    ::close(fd_);  // locked a file its holder had just removed: open the current one
    fd_ = -1;
    if (attempt == 10)
      throw InputError(dir, "in use by other sessions (its lock file keeps being replaced); try again");
  }
  if (lock_error != 0) {
    const std::string holder = ReadHolder(fd_);
    ::close(fd_);
    fd_ = -1;
    if (lock_error != EWOULDBLOCK)
      throw InputError(path, std::string("cannot lock: ") + std::strerror(lock_error));
    throw InputError(dir, "in use by another session (" +
                              (holder.empty() ? std::string("starting up") : holder) +
                              "); wait for it to finish or stop it, then try again");
  }
  const std::string holder = "pid " + std::to_string(::getpid()) + " on host " + HostName() +
                             " since " + IsoTimeUtc() + ": " + purpose + "\n";
  // Best effort: the lock itself is what protects; the text only names the holder.
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, holder.data(), holder.size(), 0) > 0)
    ::fsync(fd_);
}

RunDirectoryLock::~RunDirectoryLock() {
  if (fd_ < 0) return;
  if (remove_if_unused_) {
    // Nothing but the lock file: the session wrote nothing, and leaves nothing behind.
    std::error_code ec;
    auto it = std::filesystem::directory_iterator(dir_, ec);
    const bool only_lock = !ec && it != std::filesystem::directory_iterator() &&
                           it->path().filename() == kRunLockName &&
                           std::next(it, 1) == std::filesystem::directory_iterator();
    if (only_lock && ::unlink((dir_ + "/" + kRunLockName).c_str()) == 0) {
      ::close(fd_);
      ::rmdir(dir_.c_str());  // fails harmlessly if another session wrote into it meanwhile
      return;
    }
  }
  if (::ftruncate(fd_, 0) != 0) {  // the next reader sees no stale holder; harmless if it fails
  }
  ::close(fd_);  // releases the flock
}

std::string SessionTempSuffix() { return ".tmp." + std::to_string(::getpid()); }

}  // namespace photomodel
