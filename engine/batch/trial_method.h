// What a trial runs to find the pose (the spec's "optimizer" object): one of the optimizers of
// engine/optim on the photo-model fitness, or kind "features", the optimizer-free OpenCV peer of
// engine/feature_pose.h, which reads the images instead of the fitness. Both end in the same trial
// record, so a sweep over "kind" compares them in one experiment.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/accurate_estimator.h"
#include "engine/estimator.h"
#include "engine/feature_pose.h"
#include "engine/frame_source.h"
#include "engine/json_reader.h"

namespace photomodel {

inline constexpr const char* kFeatureMethodKind = "features";

// The optimizer kinds, "features" and "accurate" (engine/accurate_estimator.h).
std::vector<std::string> TrialMethodKinds();

// Validates the settings (kind, unknown keys, ranges; InputError naming the field) and returns
// them resolved with every default, "kind" included.
Json ResolveTrialMethod(const JsonReader& settings);
bool IsFeatureMethod(const Json& resolved);
bool IsAccurateMethod(const Json& resolved);
// One of engine/optim's optimizers on an Objective (not the peer, not the accurate pipeline).
bool IsSearchOptimizer(const Json& resolved);

FeaturePoseOptions FeaturePoseOptionsFromJson(const JsonReader& r);
Json FeaturePoseOptionsToJson(const FeaturePoseOptions& o);

// The peer's model view of one cloth for one setting: built once per run, like the photo-model,
// so a trial's time is the recognition alone.
std::unique_ptr<FeaturePoseEstimator> MakeFeatureEstimator(const Json& resolved, const ModelImagePair& model_images,
                                                           const ModelCamera& model_camera,
                                                           const ModelOptions& model_options);

// The feature peer on one frame. Its pose is scored with the photo-model fitness so the tables
// compare like with like; it spends no fitness evaluations on the search. Without enough matches
// it has no pose: `found` is false and the record's pose is the search range's centre, a
// placeholder that counts as neither recognised nor correct.
// With "refine": {GA settings} the peer's pose (when it has one) seeds the GA's first population,
// and the GA's search (seeded by `seed`) gives the pose: a hybrid that always has one.
struct FeatureTrialInput {
  const FeaturePoseEstimator& estimator;
  const StereoRig& rig;
  const StereoFrame& frame;
  const FitnessEvaluator& fitness;
  const SearchSpace& space;
  const Json& settings;  // the resolved method
  uint64_t seed = 0;
};
EstimateResult RunFeatureTrial(const FeatureTrialInput& input);

// The peer's pose as seeds for a search: none without one, else its canonical pose. Shared by the
// hybrid above and kind "accurate".
std::vector<Pose> PeerSeeds(const FeaturePoseResult& found);

// Kind "accurate" on one frame (engine/accurate_estimator.h): with `estimator` (its
// "feature_seed"), the peer runs first, inside the trial's time, and seeds the search.
struct AccurateTrialInput {
  const FeaturePoseEstimator* estimator = nullptr;  // null: no feature seed
  const StereoRig& rig;
  const StereoFrame* frame = nullptr;  // the images, with `estimator`
  const FitnessEvaluator& fitness;         // the spec's model
  const FitnessEvaluator& refine_fitness;  // the model of its "refine_model"
  Eigen::Vector2d refine_origin_mm;        // and that model's origin (RefinementModel::origin_mm)
  const SearchSpace& space;
  const Json& settings;  // the resolved method
  uint64_t seed = 0;
  const FitnessEvaluator* search_fitness = nullptr;  // the model of its "search_model"; null: `fitness`
};
EstimateResult RunAccurateTrial(const AccurateTrialInput& input);

}  // namespace photomodel
