// Detect, then track: where the tracker's first frame starts (PoseTracker::SetInitialPoses). A
// random start with a few GA generations per frame can hold a false peak for a whole sequence
// (No.4's stripes: 6-18 mm deep for 22 frames; the white towel No.11: its quarter turn for all 40),
// so the first frame is searched as a single recognition would be.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

#include "engine/accurate_estimator.h"
#include "engine/feature_pose.h"
#include "engine/fitness.h"

namespace photomodel {

// Kind accurate's options as tracking uses them: its defaults with the refinement model's origin at
// its filled silhouette's centroid (`refine_origin` "silhouette"), with which the tracking
// benchmark measured (with the paper's origin, No.4's stripes tracked at 1.46 deg instead of 0.22),
// and its grid stratified with about 2000 S_in points (docs/fitness.md, "The model grid": the
// regular grid's tilt bias kept No.3 0.8 deg off in every frame).
AccurateOptions TrackingAccurateOptions();

class TrackingDetector {
 public:
  // `model` is the tracked photo-model (made from `images` with ModelOptions{}); `options` kind
  // accurate's, whose refinement model (and refine_origin) must be the tracker's.
  TrackingDetector(const ModelImagePair& images, const ModelCamera& camera, const PhotoModel& model,
                   FitnessOptions fitness, AccurateOptions options, SearchSpace space,
                   uint64_t seed);
  // The first frame's poses, in the tracked model's frame: the feature peer's, or where it finds
  // none (a cloth without texture, such as the black No.2 and the white No.11) kind accurate's
  // whole single-shot pipeline's best pose (its quarter turns included). Not both: the single-shot
  // search on every cloth moved No.4 off its track on one of three lab draws (bench/README.md,
  // "Eighth round").
  std::vector<Pose> Detect(const StereoRig& rig, const cv::Mat& left_rgb,
                           const cv::Mat& right_rgb) const;
  // The refinement model it searches with (BuildRefinementModel of `options`), for the tracker's
  // PoseTracker::SetRefinementModel: made once, shared.
  const std::optional<RefinementModel>& refinement_model() const { return refine_; }

 private:
  PhotoModel model_;
  FitnessOptions fitness_, own_fitness_;
  AccurateOptions options_;
  SearchSpace space_;
  uint64_t seed_;
  FeaturePoseEstimator peer_;
  std::optional<RefinementModel> refine_, search_;
};

}  // namespace photomodel
