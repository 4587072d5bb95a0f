// What a run will cost before it starts (`photomodel run --check`): trials, fitness evaluations
// (upper bounds from the optimizer settings) and an estimate of the CPU time; and the caps that
// refuse a plan too large to be meant (docs/run_directory.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/batch/experiment_spec.h"
#include "engine/frame_source.h"

namespace photomodel {

// More trials than this in one run is a typo (10^6 repeats of 10^5 sweep points); ExpandTrials
// would fill memory before the first trial.
inline constexpr double kMaxPlannedTrials = 1e7;
// The CPU time of one fitness evaluation the estimate assumes: about 31 ms for a paper GA
// recognition (60 x 201 evaluations) on paper-size images, one core (README "Speed").
inline constexpr double kSecondsPerEvaluation = 2.6e-6;

// A plan whose estimated CPU time (RunCost::CpuSeconds) is above this is refused unless the user
// confirms it (`photomodel run --yes`): a spec that would keep a machine busy for days is more
// often a typo (a repeat count, a population) than meant. 24 CPU hours: the shipped paper
// experiment (experiments/paper_illumination.json) plans far less (docs/run_directory.md).
inline constexpr double kCpuBudgetSeconds = 24 * 3600;

struct RunCost {
  double trials = 0;
  double trial_evaluations = 0;  // upper bound over all trials
  bool evaluations_known = true; // false when an optimizer's budget is not fixed ("grid")
  double distribution_frames = 0;
  double distribution_evaluations = 0;
  double CpuSeconds() const {
    return (trial_evaluations + distribution_evaluations) * kSecondsPerEvaluation;
  }
};

// An upper bound on the fitness evaluations of one trial with these resolved settings; a negative
// value when the settings fix no budget.
double EvaluationsPerTrial(const Json& resolved_method);

// Requires ResolveConditions. Counts without expanding the trials.
RunCost EstimateRunCost(const ExperimentSpec& spec, const std::vector<FrameKey>& keys);

// "360 trials x <= 12060 evaluations = 4.34e+06, 2 distribution frames x 4000 evaluations;
// about 11 s of CPU time (at 2.6 us per evaluation)".
std::string DescribeRunCost(const RunCost& cost);

// Throws InputError naming the spec when the plan exceeds kMaxPlannedTrials.
void RequirePlanWithinLimits(const RunCost& cost, const ExperimentSpec& spec);
// Throws InputError naming the spec when its CPU time is above kCpuBudgetSeconds and the user has
// not `confirmed` it (--yes).
void RequireWithinBudget(const RunCost& cost, const ExperimentSpec& spec, bool confirmed);

}  // namespace photomodel
