#include "engine/batch/results_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/error.h"
#include "engine/input_file.h"

namespace photomodel {
namespace {

std::string SystemError(const std::string& what) { return what + ": " + std::strerror(errno); }

void WriteAll(int fd, const std::string& data, const std::string& path) {
  size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(SystemError(path + ": write failed"));
    }
    written += static_cast<size_t>(n);
  }
}

}  // namespace

TrialLog ReadTrialLog(const std::string& path) {
  TrialLog log;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return log;
  const std::string text = ReadInputFile(path, InputKind::kTrialLog);
  size_t start = 0;
  for (size_t number = 1; start < text.size(); ++number) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) {  // the writer was stopped mid-line
      log.torn = TrialLogLine{number, text.substr(start), "torn (no newline: an interrupted write)"};
      ++log.dropped_lines;
      break;
    }
    std::string line = text.substr(start, end - start);
    start = end + 1;
    log.good_bytes = start;
    std::string problem;
    try {
      Json j = Json::parse(line);
      if (!j.is_object()) {
        problem = "not a JSON object";
      } else if (!j.contains("trial_id") || !j["trial_id"].is_string()) {
        problem = "no string \"trial_id\"";
      } else {
        log.records.push_back(std::move(j));
        log.lines.push_back(std::move(line));
        log.line_numbers.push_back(number);
        continue;
      }
    } catch (const Json::exception& e) {
      problem = std::string("malformed JSON (") + e.what() + ")";
    }
    log.corrupt.push_back(TrialLogLine{number, std::move(line), std::move(problem)});
    ++log.dropped_lines;
  }
  return log;
}

TrialAppender::TrialAppender(const std::string& path, long long truncate_to) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path, SystemError("cannot open for appending"));
  if (truncate_to >= 0 && ::ftruncate(fd_, truncate_to) != 0)
    throw std::runtime_error(SystemError(path + ": cannot truncate"));
  if (truncate_to >= 0) ::fsync(fd_);
}

TrialAppender::~TrialAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void TrialAppender::Append(const std::string& record) {
  std::string line = record;
  line.push_back('\n');
  std::lock_guard<std::mutex> lock(mutex_);
  // A failed write (disk full) must not leave part of a line that the next record would be
  // glued to: cut the file back to where this record started.
  const off_t start = ::lseek(fd_, 0, SEEK_END);
  try {
    WriteAll(fd_, line, path_);
  } catch (...) {
    if (start >= 0 && ::ftruncate(fd_, start) == 0) ::fsync(fd_);
    throw;
  }
  if (::fsync(fd_) != 0) throw std::runtime_error(SystemError(path_ + ": fsync failed"));
}

void WriteTrialLog(const std::string& path, const std::vector<std::string>& lines) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(tmp, SystemError("cannot write"));
  std::string data;
  for (const auto& l : lines) data.append(l).push_back('\n');
  try {
    WriteAll(fd, data, tmp);
  } catch (...) {  // disk full: the old file is intact; don't leave a partial copy taking space
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::fsync(fd);
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot replace: " + ec.message());
}

std::string IsoTimeUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

void WriteStatus(const std::string& path, const std::string& state, size_t total, size_t done) {
  WriteJsonFile(
      path, Json{{"state", state}, {"total", total}, {"done", done}, {"updated", IsoTimeUtc()}});
}

}  // namespace photomodel
