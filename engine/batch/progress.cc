#include "engine/batch/progress.h"

#include <cmath>

namespace photomodel {

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof(buffer), "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(buffer, sizeof(buffer), "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%lds", s);
  }
  return buffer;
}

ProgressReporter::ProgressReporter(std::string label, size_t total, size_t already_done,
                                   bool terminal, std::FILE* out, double log_interval_seconds)
    : label_(std::move(label)),
      total_(total),
      done_(already_done),
      start_done_(already_done),
      terminal_(terminal),
      out_(out),
      interval_seconds_(terminal ? 0.2 : log_interval_seconds),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

size_t ProgressReporter::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

void ProgressReporter::Step() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_print_).count() >= interval_seconds_) {
    last_print_ = now;
    Print(false);
  }
}

void ProgressReporter::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  Print(true);
}

void ProgressReporter::Print(bool final_line) {
  if (!out_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_ - start_done_) / elapsed : 0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : NAN;
  const double percent =
      total_ ? 100.0 * static_cast<double>(done_) / static_cast<double>(total_) : 100.0;
  if (terminal_) {
    std::fprintf(out_, "\r\033[K%s %zu/%zu (%.0f%%) %.2f/s ETA %s", label_.c_str(), done_, total_,
                 percent, rate, final_line ? "0s" : FormatDuration(eta).c_str());
    if (final_line) std::fprintf(out_, " elapsed %s\n", FormatDuration(elapsed).c_str());
  } else {
    std::fprintf(out_, "%s %zu/%zu (%.0f%%) %.2f/s elapsed %s ETA %s\n", label_.c_str(), done_,
                 total_, percent, rate, FormatDuration(elapsed).c_str(),
                 final_line ? "0s" : FormatDuration(eta).c_str());
  }
  std::fflush(out_);
}

}  // namespace photomodel
