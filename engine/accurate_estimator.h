// The project's most accurate recognition, optimizer kind "accurate" (docs/ga.md, "Beyond the
// paper: accurate"): the paper's GA on a coarse-to-fine model (1/16 of the points, then 1/4, then
// all, each stage stopping when it stops improving), then local refinement on the continuous
// fitness from its best pose, that pose turned half a turn, and its other distinct top candidates;
// the refined pose with the highest continuous fitness wins. The paper's GA stays the default.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/estimator.h"
#include "engine/fitness.h"
#include "engine/optim/genetic_algorithm.h"
#include "engine/optim/local_refinement.h"

namespace photomodel {

inline constexpr const char* kAccurateMethodKind = "accurate";

struct AccurateStage {
  int divisor = 1;          // the model subset: about 1/divisor of the points
  int max_generations = 0;  // GA generations at most...
  int stall_generations = 0;  // ... stopping earlier after this many without improvement
};

struct AccurateOptions {
  GaOptions ga;  // the GA's operators and population; generations and stall come from `stages`
  std::vector<AccurateStage> stages{{16, 150, 30}, {4, 40, 10}, {1, 15, 5}};
  int candidates = 4;              // distinct top poses of the GA refined (the best included)
  bool turned_candidate = true;    // also refine the best turned half a turn about the model's z
  double distinct_mm = 15.0;       // candidates differ by more than this...
  double distinct_deg = 8.0;       // ... or this rotation
  RefineOptions refine;
  void Validate(const std::string& where) const;
};
Json AccurateOptionsToJson(const AccurateOptions& o);
AccurateOptions AccurateOptionsFromJson(const JsonReader& r);

// `result.best` is the paper fitness at the chosen pose (like every method's record);
// summary.best_fitness the continuous fitness it was chosen by.
EstimateResult EstimateAccurate(const FitnessEvaluator& fitness, const SearchSpace& space,
                                const AccurateOptions& options, uint64_t seed);

// The candidates' refinement alone, for tracking: refines each start on the continuous fitness
// and returns the best.
RefineResult RefineBest(const FitnessEvaluator& fitness, const std::vector<Pose>& starts,
                        const RefineOptions& options);

}  // namespace photomodel
