#include "engine/camera.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "engine/error.h"
#include "engine/rng.h"

namespace photomodel {
namespace {

PinholeCamera DistortedCamera() {
  PinholeCamera c;
  c.width = 640;
  c.height = 480;
  c.fx = 532.8;
  c.fy = 531.9;
  c.cx = 342.5;
  c.cy = 233.9;
  c.distortion = {-0.28, 0.09, 0.0012, -0.0003, 0.02};
  return c;
}

// Realistic coefficients of each OpenCV model (a wide-angle lens; the tilt is half a degree).
std::vector<double> Coefficients(size_t count) {
  const std::vector<double> all = {-0.28, 0.09, 0.0012, -0.0003, 0.02, 0.05, -0.01, 0.004,
                                   0.0015, -0.0004, -0.0011, 0.0003, 0.0087, -0.0052};
  return std::vector<double>(all.begin(), all.begin() + static_cast<long>(count));
}

class DistortionModelTest : public ::testing::TestWithParam<size_t> {
 protected:
  PinholeCamera Camera() const {
    PinholeCamera c = DistortedCamera();
    c.distortion = Coefficients(GetParam());
    return c;
  }
};

TEST_P(DistortionModelTest, ProjectionEqualsOpenCvProjectPoints) {
  const PinholeCamera camera = Camera();
  Rng rng(7);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 500; ++i)
    points.emplace_back(rng.Uniform(-300, 300), rng.Uniform(-250, 250), rng.Uniform(400, 1200));
  const cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.1, -0.2, 0.05);
  const cv::Mat tvec = (cv::Mat_<double>(3, 1) << 10, -20, 30);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, rvec, tvec, camera.CameraMatrix(), camera.DistortionCoeffs(), expected);
  cv::Mat rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = rotation.at<double>(i, j);
  const Eigen::Vector3d t(10, -20, 30);
  for (size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector2d pixel;
    ASSERT_TRUE(camera.Project(r * Eigen::Vector3d(points[i].x, points[i].y, points[i].z) + t, &pixel));
    EXPECT_NEAR(pixel.x(), expected[i].x, 1e-6);
    EXPECT_NEAR(pixel.y(), expected[i].y, 1e-6);
  }
}

TEST_P(DistortionModelTest, UnprojectDistortedInvertsProject) {
  const PinholeCamera camera = Camera();
  for (double u : {20.0, 200.0, 342.5, 600.0})
    for (double v : {15.0, 233.9, 460.0}) {
      const Eigen::Vector3d ray = camera.UnprojectDistorted(Eigen::Vector2d(u, v));
      Eigen::Vector2d back;
      ASSERT_TRUE(camera.Project(ray * 800.0, &back));
      EXPECT_NEAR(back.x(), u, 1e-6);
      EXPECT_NEAR(back.y(), v, 1e-6);
    }
}

TEST_P(DistortionModelTest, SurvivesJsonRoundTripWithEveryCoefficient) {
  const PinholeCamera camera = Camera();
  const PinholeCamera back = CameraFromJson(JsonReader(CameraToJson(camera), "test"));
  EXPECT_EQ(back.distortion, camera.distortion);
}

INSTANTIATE_TEST_SUITE_P(OpenCvModels, DistortionModelTest, ::testing::Values(4, 5, 8, 12, 14));

TEST(PinholeCameraTest, CoefficientCountsOpenCvDoesNotDefineAreRefusedNamingTheCount) {
  PinholeCamera c = DistortedCamera();
  for (size_t count : {1, 3, 6, 7, 9, 13, 15}) {
    c.distortion.assign(count, 0.01);
    try {
      c.Validate("rig.json: left");
      ADD_FAILURE() << count << " coefficients accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(count) + " distortion coefficients"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(PinholeCameraTest, PointsBehindTheCameraDoNotProject) {
  Eigen::Vector2d pixel;
  EXPECT_FALSE(DistortedCamera().Project(Eigen::Vector3d(0, 0, -5), &pixel));
  EXPECT_FALSE(DistortedCamera().ProjectPinhole(Eigen::Vector3d(0, 0, 0), &pixel));
}

TEST(PinholeCameraTest, ValidateRejectsNonPositiveFocalLength) {
  PinholeCamera c = DistortedCamera();
  c.fx = 0;
  EXPECT_THROW(c.Validate("cam"), InputError);
  c = DistortedCamera();
  c.width = -1;
  EXPECT_THROW(c.Validate("cam"), InputError);
}

}  // namespace
}  // namespace photomodel
