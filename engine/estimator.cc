#include "engine/estimator.h"

namespace photomodel {

EstimateResult EstimatePose(const PhotoModel& model, const StereoRig& rig, const cv::Mat& left_rgb,
                            const cv::Mat& right_rgb, const FitnessOptions& fitness_options,
                            Optimizer& optimizer, const SearchSpace& space, uint64_t seed,
                            const GenerationCallback& callback) {
  const PreparedFrame frame = PrepareFrame(rig, left_rgb, right_rgb, fitness_options.hue);
  const FitnessEvaluator fitness(model, frame, fitness_options);
  EstimateResult result;
  result.summary = optimizer.Maximize([&](const Pose& p) { return fitness.F(p); }, space, seed, callback);
  result.best = fitness.Evaluate(result.summary.best_pose);
  return result;
}

}  // namespace photomodel
