// The run's fitness distributions (paper Figs. 12-23): for each chosen frame, an x-y scan and
// angle scans through the true pose (or, without ground truth, the best pose of a search with the
// spec's optimizer and a seed derived from the frame key), written to RUN_DIR/distributions/.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/batch/experiment_spec.h"
#include "engine/fitness.h"

namespace photomodel {

struct DistributionTask {
  int index = 0;
  FrameKey frame;
  std::string stem;  // "<cloth>_<light>_<lux>lx"
  std::vector<std::string> FileNames(const DistributionSpec& spec) const;
};

// Requires ResolveConditions. One task per chosen (cloth, light, lux) at the first chosen repeat
// that exists in `keys`.
std::vector<DistributionTask> ExpandDistributions(const ExperimentSpec& spec,
                                                  const std::vector<FrameKey>& keys);

// Computes and writes the task's files (each atomically) into `directory`.
void ComputeDistribution(const ExperimentSpec& spec, const DistributionTask& task,
                         const FitnessEvaluator& fitness, const std::optional<Pose>& ground_truth,
                         const std::string& directory);

}  // namespace photomodel
