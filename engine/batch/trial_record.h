// One line of trials.jsonl (docs/run_directory.md): keys, seed, result, pose errors, effort, time.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/batch/experiment_spec.h"
#include "engine/batch/trial_expansion.h"
#include "engine/estimator.h"

namespace photomodel {

using OrderedJson = nlohmann::ordered_json;

struct TrialTiming {
  double wall_seconds = 0;
  double cpu_seconds = 0;  // CLOCK_THREAD_CPUTIME_ID of the worker during the search
};

// The record, fields in the documented order (plus "index", the trial's position in the full
// expansion, used to order merged shards).
OrderedJson MakeTrialRecord(const ExperimentSpec& spec, const TrialSpec& trial,
                            const SweepPoint& point, const EstimateResult& result,
                            const std::optional<Pose>& ground_truth, const PhotoModel& model,
                            const TrialTiming& timing);

// The fields that depend on the machine and load (wall_seconds, cpu_seconds): equality of two runs
// is equality of records without them.
Json WithoutTimings(Json record);

// CPU time of the calling thread, in seconds.
double ThreadCpuSeconds();

}  // namespace photomodel
