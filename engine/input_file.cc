#include "engine/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "engine/error.h"

namespace photomodel {
namespace {

constexpr uint64_t kMiB = 1024 * 1024;

std::string FileTypeName(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string MiBText(uint64_t bytes) { return std::to_string(bytes / kMiB) + " MiB"; }

// Opens without blocking (O_NONBLOCK: a FIFO without a writer does not wait) and checks the type
// on the open descriptor, so that what is checked is what is read.
int OpenChecked(const std::string& path, InputKind kind, uint64_t* size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT) throw InputError(path, "cannot open file (missing or unreadable)");
    throw InputError(path, std::string("cannot open file (missing or unreadable): ") +
                               std::strerror(error));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int error = errno;
    ::close(fd);
    throw InputError(path, std::string("cannot read file: ") + std::strerror(error));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(path, "is " + FileTypeName(st.st_mode) + ", expected a regular file (" +
                               InputKindName(kind) + ")");
  }
  *size = static_cast<uint64_t>(st.st_size);
  if (*size > MaxInputBytes(kind)) {
    ::close(fd);
    throw InputError(path, "file of " + std::to_string(*size) + " bytes exceeds the limit of " +
                               MiBText(MaxInputBytes(kind)) + " for " + InputKindName(kind) +
                               " files");
  }
  return fd;
}

}  // namespace

uint64_t MaxInputBytes(InputKind kind) {
  switch (kind) {
    case InputKind::kSpec: return 4 * kMiB;
    case InputKind::kRig: return 1 * kMiB;
    case InputKind::kManifest: return 64 * kMiB;
    case InputKind::kModel: return 64 * kMiB;
    case InputKind::kImage: return 512 * kMiB;
    case InputKind::kJson: return 256 * kMiB;
    case InputKind::kTrialLog: return 4096 * kMiB;
    case InputKind::kText: return 16 * kMiB;
  }
  return 0;
}

const char* InputKindName(InputKind kind) {
  switch (kind) {
    case InputKind::kSpec: return "spec";
    case InputKind::kRig: return "rig or camera";
    case InputKind::kManifest: return "manifest";
    case InputKind::kModel: return "photo-model";
    case InputKind::kImage: return "image";
    case InputKind::kJson: return "JSON";
    case InputKind::kTrialLog: return "trial log";
    case InputKind::kText: return "text table";
  }
  return "input";
}

uint64_t RequireRegularInput(const std::string& path, InputKind kind) {
  uint64_t size = 0;
  ::close(OpenChecked(path, kind, &size));
  return size;
}

std::string ReadInputFile(const std::string& path, InputKind kind) {
  uint64_t size = 0;
  const int fd = OpenChecked(path, kind, &size);
  // Read at most the cap even if the file grows meanwhile.
  const uint64_t cap = MaxInputBytes(kind);
  std::string data;
  data.reserve(static_cast<size_t>(size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      const int error = errno;
      ::close(fd);
      throw InputError(path, std::string("cannot read file: ") + std::strerror(error));
    }
    if (n == 0) break;
    data.append(buffer, static_cast<size_t>(n));
    if (data.size() > cap) {
      ::close(fd);
      throw InputError(path, "file grew beyond the limit of " + MiBText(cap) + " while read");
    }
  }
  ::close(fd);
  return data;
}

}  // namespace photomodel
