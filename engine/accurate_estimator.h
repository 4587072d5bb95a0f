// The project's most accurate recognition, optimizer kind "accurate" (docs/ga.md, "Beyond the
// paper: accurate"): the paper's GA on a coarse-to-fine model (1/16 of the points, then 1/4, then
// all, each stage stopping when it stops improving), its first population seeded with the feature
// peer's pose where the cloth has texture, then local refinement on the continuous fitness of a
// photo-model without the S_in/S_out gap, from the GA's best pose, that pose turned half a turn,
// its other distinct top candidates and the peer's pose; the refined pose with the highest
// continuous fitness wins. The paper's GA and its model stay the default.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/estimator.h"
#include "engine/feature_pose.h"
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
  // Every start is refined with at most this many evaluations, and only the best of them on to
  // refine.max_evaluations (0: every start gets the whole budget).
  int screen_evaluations = 100;
  // Not the paper's model: the refinement's photo-model is made from the same model images with
  // these model options changed (docs/ga.md: the spec's 6 px gap between S_in and S_out biases
  // depth). Null: the refinement uses the spec's model.
  Json refine_model = Json{{"outer_gap_px", 0}};
  // Run the feature peer (engine/feature_pose.h) with these settings first; where it finds a
  // pose, that pose joins the GA's first population and the refinement's starts. Nullopt: no
  // feature seed.
  std::optional<FeaturePoseOptions> feature_seed = FeaturePoseOptions{};
  void Validate(const std::string& where) const;
};
Json AccurateOptionsToJson(const AccurateOptions& o);
AccurateOptions AccurateOptionsFromJson(const JsonReader& r);

// The refinement's model options: `model` (the spec's) with `options.refine_model` applied, or
// nullopt when the refinement uses the spec's model itself.
std::optional<ModelOptions> RefinementModelOptions(const ModelOptions& model, const AccurateOptions& options);

struct AccurateInput {
  const FitnessEvaluator& fitness;         // the spec's model: the global search, the record's F
  const FitnessEvaluator& refine_fitness;  // the refinement's model (may be `fitness` itself)
  const SearchSpace& space;
  std::vector<Pose> seeds;  // e.g. the feature peer's pose: in the first population and refined
};

// `result.best` is the paper fitness of the spec's model at the chosen pose (like every method's
// record); summary.best_fitness the continuous fitness of the refinement's model it was chosen by.
// `options.refine_model` and `feature_seed` are the caller's to honour (they need the model
// images): `input` says which model refines and what seeds there are.
EstimateResult EstimateAccurate(const AccurateInput& input, const AccurateOptions& options, uint64_t seed);

// The candidates' refinement alone, for tracking: refines each start on the continuous fitness
// and returns the best.
RefineResult RefineBest(const FitnessEvaluator& fitness, const std::vector<Pose>& starts,
                        const RefineOptions& options);

}  // namespace photomodel
