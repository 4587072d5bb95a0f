#include "engine/feature_pose.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "tests/engine/test_scene.h"

namespace photomodel {
namespace {

TEST(FeaturePoseTest, RecoversThePoseOfTheRenderedPair) {
  const auto& s = testing::SharedScene();
  const ModelImagePair images = RenderIdealModelImages(DefaultModelCamera(), DemoShirt(), DefaultBackgroundRgb());
  const FeaturePoseEstimator estimator(images, DefaultModelCamera(), ModelOptions{});
  ASSERT_GT(estimator.model_keypoints(), 20);
  const FeaturePoseResult r = estimator.Estimate(s.rig, s.frame.left_rgb, s.frame.right_rgb);
  ASSERT_TRUE(r.found) << r.failure;
  const double dxy = std::hypot(r.pose.x_mm - s.truth.x_mm, r.pose.y_mm - s.truth.y_mm);
  std::printf("features: %d model keypoints, inliers %d/%d, x-y error %.2f mm, depth error %.2f mm, "
              "in-plane error %.2f deg, rotation error %.2f deg\n",
              estimator.model_keypoints(), r.inliers_left, r.inliers_right, dxy,
              r.pose.z_mm - s.truth.z_mm, InPlaneErrorDeg(r.pose, s.truth), RotationErrorDeg(r.pose, s.truth));
  EXPECT_LT(dxy, 5.0);
  EXPECT_LT(std::abs(r.pose.z_mm - s.truth.z_mm), 30.0);
  EXPECT_LT(std::abs(InPlaneErrorDeg(r.pose, s.truth)), 2.0);
}

TEST(FeaturePoseTest, ReportsFailureOnAnEmptyTable) {
  const auto& s = testing::SharedScene();
  const ModelImagePair images = RenderIdealModelImages(DefaultModelCamera(), DemoShirt(), DefaultBackgroundRgb());
  const FeaturePoseEstimator estimator(images, DefaultModelCamera(), ModelOptions{});
  const cv::Mat empty(480, 640, CV_8UC3, cv::Scalar(70, 140, 80));
  const FeaturePoseResult r = estimator.Estimate(s.rig, empty, empty);
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.failure.empty());
}

}  // namespace
}  // namespace photomodel
