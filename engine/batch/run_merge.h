// Merging shard run directories (`photomodel run --shard K/N`) into one run directory that equals
// the run made without shards.
#pragma once

#include <string>
#include <vector>

namespace photomodel {

struct MergeSummary {
  size_t shards = 0;
  size_t trials = 0;
  size_t distributions = 0;
};

// Checks that the shards come from one spec (spec hash), one dataset (dataset hash) and one shard
// count, that every shard 0..N-1 is present and finished, and that no trial is recorded twice with
// different results; then writes `out_dir` (which must be empty or absent). Throws InputError.
MergeSummary MergeRuns(const std::string& out_dir, const std::vector<std::string>& shard_dirs);

}  // namespace photomodel
