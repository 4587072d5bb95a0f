#include "engine/pose_tracker.h"

#include "engine/accurate_estimator.h"
#include "engine/error.h"
#include "engine/rng.h"

namespace photomodel {

void TrackingOptions::Validate(const std::string& where) const {
  ga.Validate(where + ".ga");
  refine_options.Validate(where + ".refine_options");
  if (generations_per_frame < 1) throw InputError(where + ".generations_per_frame", "expected value >= 1");
}

PoseTracker::PoseTracker(PhotoModel model, StereoRig rig, FitnessOptions fitness_options,
                         SearchSpace space, TrackingOptions options, uint64_t seed)
    : model_(std::move(model)),
      rig_(std::move(rig)),
      fitness_options_(std::move(fitness_options)),
      space_(space),
      options_(std::move(options)),
      seed_(seed) {
  options_.Validate("tracking");
  space_.Validate("tracking search space");
  options_.ga.max_generations = options_.generations_per_frame;
  options_.ga.stall_generations = 0;
}

void PoseTracker::SetRefinementModel(PhotoModel model) {
  model.Validate("tracking refinement model");
  refine_model_ = std::move(model);
}

TrackingStep PoseTracker::Step(const cv::Mat& left_rgb, const cv::Mat& right_rgb) {
  const PreparedFrame frame = PrepareFrame(rig_, left_rgb, right_rgb, fitness_options_.hue);
  const FitnessEvaluator fitness(model_, frame, fitness_options_);
  GeneticAlgorithm ga(options_.ga);
  ga.SetInitialPoses(population_);  // empty on the first frame: a random start
  const uint64_t seed = DeriveSeed(seed_, "frame" + std::to_string(frame_index_++));
  const OptimizerSummary summary =
      ga.Maximize([&](const Pose& p) { return fitness.F(p); }, space_, seed);
  population_ = ga.FinalPopulation();
  if (!options_.refine) return TrackingStep{summary.best_pose, summary.best_fitness, summary.evaluations};
  const RefineResult refined =
      refine_model_ ? RefineBest(FitnessEvaluator(*refine_model_, frame, fitness_options_), {summary.best_pose},
                                 options_.refine_options)
                    : RefineBest(fitness, {summary.best_pose}, options_.refine_options);
  if (!population_.empty()) population_.front() = refined.pose;  // the fittest slot (sorted)
  return TrackingStep{refined.pose, fitness.Evaluate(refined.pose).f, summary.evaluations + refined.evaluations};
}

}  // namespace photomodel
