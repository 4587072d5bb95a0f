// The run directory's files (docs/run_directory.md): the append-only, crash-safe trials.jsonl and
// the atomically replaced status.json.
#pragma once

#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "engine/json_reader.h"

namespace photomodel {

// A line of trials.jsonl that is not a record: its 1-based number, its text and what is wrong.
struct TrialLogLine {
  size_t number = 0;
  std::string text;
  std::string problem;
};

struct TrialLog {
  std::vector<Json> records;          // every complete, parseable record, in file order
  std::vector<std::string> lines;     // the same records as written (field order kept)
  std::vector<size_t> line_numbers;   // 1-based line of each record
  std::vector<TrialLogLine> corrupt;  // complete lines (newline-terminated) that are not records
  std::optional<TrialLogLine> torn;   // a last line without its newline: an interrupted write
  size_t good_bytes = 0;              // length of the file without the torn last line
  size_t dropped_lines = 0;           // corrupt lines + the torn one
};

// Reads trials.jsonl. A missing file gives no records. Only the last line can be torn (the writer
// writes a line and its newline with one write); a complete line anywhere that does not parse as
// a JSON object with a string "trial_id" is corrupt, and the records around it are still read.
TrialLog ReadTrialLog(const std::string& path);

// Appends records to trials.jsonl: each as one line, written with a single write() (looping only
// if the kernel writes part of it) and made durable with fsync() before Append returns.
// Thread-safe.
class TrialAppender {
 public:
  // Opens (creating) `path` for appending. With `truncate_to` set, first cuts the file to that many
  // bytes (dropping a torn tail found by ReadTrialLog).
  explicit TrialAppender(const std::string& path, long long truncate_to = -1);
  ~TrialAppender();
  TrialAppender(const TrialAppender&) = delete;
  TrialAppender& operator=(const TrialAppender&) = delete;

  // `record` must be a single line of JSON (no newline); the newline is added here.
  void Append(const std::string& record);

 private:
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

// Writes `lines` as a complete trials.jsonl, atomically (a temporary file named for this session,
// fsync, rename).
void WriteTrialLog(const std::string& path, const std::vector<std::string>& lines);

// status.json: {"state", "total", "done", "updated"}; written atomically.
void WriteStatus(const std::string& path, const std::string& state, size_t total, size_t done);

// Current UTC time as ISO-8601 ("2026-12-12T05:30:00Z").
std::string IsoTimeUtc();

}  // namespace photomodel
