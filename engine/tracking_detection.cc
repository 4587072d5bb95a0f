#include "engine/tracking_detection.h"

#include "engine/batch/trial_method.h"

namespace photomodel {

AccurateOptions TrackingAccurateOptions() {
  AccurateOptions options;
  options.refine_origin = "silhouette";
  options.refine_model["grid_points"] = 2000;
  options.refine_model["stratified_grid"] = true;
  return options;
}

TrackingDetector::TrackingDetector(const ModelImagePair& images, const ModelCamera& camera,
                                   const PhotoModel& model, FitnessOptions fitness,
                                   AccurateOptions options, SearchSpace space, uint64_t seed)
    : model_(model),
      fitness_(std::move(fitness)),
      own_fitness_(AccurateFitnessOptions(fitness_, options)),
      options_(std::move(options)),
      space_(space),
      seed_(seed),
      peer_(images, camera, ModelOptions{}, options_.feature_seed.value_or(DefaultFeatureSeed())),
      refine_(BuildRefinementModel(images, camera, ModelOptions{}, options_)),
      search_(BuildSearchModel(images, camera, ModelOptions{}, options_)) {}

std::vector<Pose> TrackingDetector::Detect(const StereoRig& rig, const cv::Mat& left_rgb,
                                           const cv::Mat& right_rgb) const {
  std::vector<Pose> seeds = PeerSeeds(peer_.Estimate(rig, left_rgb, right_rgb));
  if (!seeds.empty()) return seeds;
  const PreparedFrame frame = PrepareFrame(rig, left_rgb, right_rgb, fitness_.hue);
  const FitnessEvaluator fitness(model_, frame, fitness_);
  std::optional<FitnessEvaluator> refine, search;
  if (refine_) refine.emplace(refine_->model, frame, own_fitness_);
  if (search_) search.emplace(search_->model, frame, own_fitness_);
  const Eigen::Vector2d origin = refine_ ? refine_->origin_mm : Eigen::Vector2d::Zero();
  const EstimateResult found = EstimateAccurate(
      {fitness, refine ? *refine : fitness, space_, {}, origin, search ? &*search : nullptr},
      options_, seed_);
  return {WithModelOrigin(found.summary.best_pose, -origin)};
}

}  // namespace photomodel
