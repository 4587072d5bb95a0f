// A run directory's rules in one place (docs/run_directory.md): what may be opened, who may write
// it (an exclusive lock for the whole session), which earlier records a resume keeps (and where
// the others go), and the check that a finished run holds every planned trial exactly once.
// The batch runner (batch_runner.h) only computes trials and hands their records here.
#pragma once

#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "engine/batch/results_store.h"
#include "engine/batch/run_lock.h"
#include "engine/json_reader.h"

namespace photomodel {

inline constexpr const char* kQuarantineName = "quarantine.jsonl";

// What a session is to record: the run's identity and this shard's trials.
struct RunPlan {
  Json resolved_spec;                  // written as spec.resolved.json
  std::string spec_hash;
  std::string dataset_hash;
  std::string shard;                   // "K/N"
  Json new_manifest;                   // the manifest a fresh run starts with
  std::vector<std::string> trial_ids;  // this shard's trials, in expansion order
};

// The first step of a session of `run`, before any costly setup (opening or simulating the
// dataset, building models) and before anything is printed: refuses a `dir` that cannot hold this
// session's run (a file; a non-empty directory that is not a run's; a run directory without
// `resume`; a directory locked by another session), creates it and locks it. Throws InputError.
// The lock is handed to RunDirectory (RunOptions::claimed) and may be held on afterwards (the
// report of `run` is written under it).
std::shared_ptr<RunDirectoryLock> ClaimRunDirectory(const std::string& dir, bool resume);

class RunDirectory {
 public:
  // Opens `dir` for one session and locks it until destroyed. A fresh run needs `dir` absent or
  // empty; with `resume` it may instead be an earlier session of the same plan (same spec hash,
  // dataset hash and shard). A directory that is neither is refused before anything is written in
  // it. On resume, records that cannot count (corrupt lines, trial ids not in the plan, second
  // records of a trial) move to quarantine.jsonl, each with its line number and a message on
  // `warn`; a torn last line is dropped. Throws InputError. `claimed`: the lock of an earlier
  // ClaimRunDirectory(dir, resume), or null to claim the directory here.
  RunDirectory(const std::string& dir, bool resume, const RunPlan& plan, std::FILE* warn,
               std::shared_ptr<RunDirectoryLock> claimed = nullptr);
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  const std::string& path() const { return dir_; }
  std::string DistributionsDir() const { return dir_ + "/distributions"; }
  // Planned trials that an earlier session recorded.
  const std::set<std::string>& Finished() const { return finished_; }

  // Adds `session` (start time, jobs, host, skipped) to manifest.json; marks the run running.
  void BeginSession(const Json& session);
  // Appends one record durably (results_store.h). Thread-safe.
  void Append(const std::string& record);
  // status.json with `done` of the shard's trials. Not thread-safe: callers serialise.
  void UpdateStatus(size_t done);
  // Checks that trials.jsonl holds every planned trial exactly once and nothing else, then
  // rewrites it in plan order and marks the run done, with `session_end` merged into this
  // session's entry. Otherwise throws std::runtime_error naming what is missing or extra and
  // leaves the file as it is (a --resume repairs it).
  void Finalize(const Json& session_end);

 private:
  void OpenExisting(const RunPlan& plan);
  void Recover(std::FILE* warn);

  std::string dir_;
  std::string trials_path_;
  std::string manifest_path_;
  std::string status_path_;
  std::vector<std::string> planned_;     // trial ids in plan order
  std::map<std::string, size_t> order_;  // trial id -> position in planned_
  std::shared_ptr<RunDirectoryLock> lock_;
  Json manifest_;
  std::set<std::string> finished_;
  std::unique_ptr<TrialAppender> appender_;  // after lock_: closed before the lock is released
};

}  // namespace photomodel
