// The batch runner: a spec and a frame source -> a run directory (docs/run_directory.md).
// Trials run on a thread pool; photo-models are built once per cloth (under the spec's reference
// condition) and each frame is prepared once and shared read-only by the trials that use it.
// Every finished trial is appended durably to trials.jsonl, so a killed run resumes where it was.
#pragma once

#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "engine/batch/experiment_spec.h"
#include "engine/batch/trial_expansion.h"
#include "engine/batch/run_lock.h"
#include "engine/frame_source.h"

namespace photomodel {

struct RunOptions {
  std::string out_dir;
  int jobs = 0;         // worker threads; <= 0: hardware concurrency
  Shard shard;          // which 1/N of the trials (and distributions) this run does
  bool resume = false;  // continue an existing run directory; otherwise it must be empty or absent
  std::FILE* log = stderr;  // progress and messages; null: silent
  std::FILE* warn = stderr;  // what --quiet does not silence: records moved to quarantine
  bool terminal = false;    // live progress line (stderr is a terminal) instead of log lines
  double log_interval_seconds = 10;
  // Identity of the dataset for the manifest; empty: a hash of the source's description, the
  // dataset spec and the frame keys.
  std::string dataset_hash;
  // The lock of ClaimRunDirectory(out_dir, resume) (run_directory.h), taken by the caller before
  // its setup; null: RunExperiment claims the directory itself.
  std::shared_ptr<RunDirectoryLock> claimed;
};

struct RunSummary {
  size_t total = 0;    // trials in this shard
  size_t skipped = 0;  // already recorded by an earlier session
  size_t ran = 0;
  size_t distributions = 0;  // distribution frames computed by this session
  double wall_seconds = 0;
};

// `spec` as parsed (conditions may say "all"); it is resolved against `source` here. The run
// directory's rules (lock, resume, quarantine, final check) are RunDirectory's (run_directory.h).
// Throws InputError on a spec that does not fit the dataset, a non-empty RUN_DIR without
// `resume`, a directory in use by another session, or a resume with a different spec or shard.
RunSummary RunExperiment(ExperimentSpec spec, FrameSource& source, const RunOptions& options);

}  // namespace photomodel
