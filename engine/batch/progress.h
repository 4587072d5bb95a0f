// Progress of a run on stderr: a live line (done/total, rate, ETA) on a terminal, plain periodic
// log lines otherwise (CI logs).
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace photomodel {

class ProgressReporter {
 public:
  // `out` may be null (silent). `already_done` counts trials finished by an earlier session.
  ProgressReporter(std::string label, size_t total, size_t already_done, bool terminal,
                   std::FILE* out, double log_interval_seconds = 10.0);
  // Thread-safe: one more unit finished.
  void Step();
  // Prints the final line.
  void Finish();
  size_t done() const;

 private:
  void Print(bool final_line);
  std::string label_;
  size_t total_, done_, start_done_;
  bool terminal_;
  std::FILE* out_;
  double interval_seconds_;
  std::chrono::steady_clock::time_point start_, last_print_;
  mutable std::mutex mutex_;
};

// "1h02m", "3m05s", "12s".
std::string FormatDuration(double seconds);

}  // namespace photomodel
