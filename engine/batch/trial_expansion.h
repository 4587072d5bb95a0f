// Trial expansion: the resolved spec -> the ordered list of trials, each with a unique key
// (docs/run_directory.md) and a seed derived from the spec seed and its pairing key (frame and
// trial index) only, so a trial's result never depends on thread count, shard or order, and every
// setting of a sweep and every run of the same spec sees the same frames and seeds (common random
// numbers: comparisons between settings or runs can be paired by the key).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/batch/experiment_spec.h"
#include "engine/frame_source.h"

namespace photomodel {

struct SweepPoint {
  std::string name = "default";     // "population=30,mutation_rate=0.01"; "default" without a sweep
  Json values = Json::object();     // the swept values of this point
  Json optimizer = Json::object();  // the full optimizer settings of this point
};

struct TrialSpec {
  int index = 0;         // position in the full expansion (all shards)
  std::string trial_id;  // "<cloth>/<light>/<lux>lx/r<repeat>/t<trial>[/<setting>]"
  std::string pair_key;  // "<cloth>/<light>/<lux>lx/r<repeat>/t<trial>": the same in every setting
  FrameKey frame;
  int trial = 0;
  int sweep_point = 0;  // index into ExpandSweep()
  uint64_t seed = 0;
};

// The Cartesian product of the sweep axes, in spec order (the last axis varies fastest), or one
// point per named optimizer ("optimizer=<name>").
std::vector<SweepPoint> ExpandSweep(const ExperimentSpec& spec);

// Requires ResolveConditions. Order: cloth, light source, lux, repeat (as listed in the resolved
// spec), sweep point, trial. Only frames present in `keys` are expanded.
std::vector<TrialSpec> ExpandTrials(const ExperimentSpec& spec, const std::vector<FrameKey>& keys);

struct Shard {
  int index = 0;  // 0 <= index < count
  int count = 1;
  bool Contains(int trial_index) const { return trial_index % count == index; }
};
// "K/N" with 0 <= K < N; throws InputError naming `where`.
Shard ParseShard(const std::string& text, const std::string& where);

}  // namespace photomodel
