#include "engine/pose_tracker.h"

#include <gtest/gtest.h>

#include <cstdio>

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

}  // namespace
}  // namespace photomodel
