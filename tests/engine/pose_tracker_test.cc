#include "engine/pose_tracker.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "engine/error.h"
#include "engine/moving_cloth.h"
#include "tests/engine/test_scene.h"

namespace photomodel {
namespace {

TEST(PoseTrackerTest, FollowsAMovingClothWithAFewGenerationsPerFrame) {
  const int n = 16;
  const std::vector<StereoFrame> frames = RenderMovingCloth(n);
  TrackingOptions options;
  options.generations_per_frame = 12;
  PoseTracker tracker(testing::SharedScene().model, DefaultRig(), FitnessOptions{},
                      SearchSpace::PaperDefault(), options, 5);
  int tracked = 0;
  for (int i = 0; i < n; ++i) {
    const TrackingStep step = tracker.Step(frames[i].left_rgb, frames[i].right_rgb);
    const Pose& truth = *frames[i].meta.ground_truth;
    const double dxy = std::hypot(step.pose.x_mm - truth.x_mm, step.pose.y_mm - truth.y_mm);
    const double dangle = std::abs(InPlaneErrorDeg(step.pose, truth));
    std::printf("frame %2d: F %.3f, x-y error %.1f mm, in-plane error %.1f deg\n", i, step.fitness, dxy, dangle);
    EXPECT_EQ(step.evaluations, 60 + 12 * 58);  // 60 individuals, 2 elites kept per generation
    if (i >= n / 2) tracked += dxy < 10 && dangle < 5;
  }
  // After the first half (the population converging from a random start) it holds on.
  EXPECT_GE(tracked, n / 2 - 1);
}

// Refinement each frame on the gap-free twin of the model (kind "accurate"'s refinement model)
// against refinement on the tracked model itself: same frames, same seed.
TEST(PoseTrackerTest, RefiningOnTheGapFreeModelTracksCloserToTheTruth) {
  const int n = 30, start_up = 10;  // bench/tracking_benchmark.cc's start-up; 30 of its 40 frames
  const std::vector<StereoFrame> frames = RenderMovingCloth(n);
  const ModelImagePair images = RenderIdealModelImages(DefaultModelCamera(), DemoShirt(), DefaultBackgroundRgb());
  ModelOptions gap_free;
  gap_free.outer_gap_px = 0;
  TrackingOptions options;
  options.refine = true;
  PoseTracker tracked_model(testing::SharedScene().model, DefaultRig(), FitnessOptions{}, SearchSpace::PaperDefault(),
                            options, 5);
  PoseTracker twin(tracked_model);
  twin.SetRefinementModel(
      {BuildPhotoModel(images.background_rgb, images.cloth_rgb, DefaultModelCamera(), gap_free), Eigen::Vector2d::Zero()});
  EXPECT_THROW(PoseTracker(tracked_model).SetRefinementModel({PhotoModel{}, Eigen::Vector2d::Zero()}), InputError);
  double te[2] = {0, 0}, re[2] = {0, 0};
  for (int i = 0; i < n; ++i) {
    const Pose& truth = *frames[i].meta.ground_truth;
    const Pose a = tracked_model.Step(frames[i].left_rgb, frames[i].right_rgb).pose;
    const Pose b = twin.Step(frames[i].left_rgb, frames[i].right_rgb).pose;
    std::printf("frame %2d: te %.2f / %.2f mm, re %.2f / %.2f deg (tracked model / gap-free)\n", i,
                TranslationErrorMm(a, truth), TranslationErrorMm(b, truth), RotationErrorDeg(a, truth),
                RotationErrorDeg(b, truth));
    if (i < start_up) continue;
    te[0] += TranslationErrorMm(a, truth) / (n - start_up);
    te[1] += TranslationErrorMm(b, truth) / (n - start_up);
    re[0] += RotationErrorDeg(a, truth) / (n - start_up);
    re[1] += RotationErrorDeg(b, truth) / (n - start_up);
  }
  std::printf("mean after the start-up: te %.2f / %.2f mm, re %.2f / %.2f deg\n", te[0], te[1], re[0], re[1]);
  EXPECT_LT(te[1], te[0]);  // 0.88 against 1.86 mm when this was written
  EXPECT_LT(re[1], re[0]);  // 0.71 against 0.84 deg
}

}  // namespace
}  // namespace photomodel
