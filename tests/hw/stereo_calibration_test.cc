// Calibration on OpenCV's real chessboard stereo pairs (tests/data/opencv-stereo-calib).
#include "hw/calibration/stereo_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>

#include "engine/error.h"

namespace photomodel {
namespace {

const std::string kDir = std::string(PHOTOMODEL_TEST_DATA_DIR) + "/opencv-stereo-calib";

TEST(ImageListTest, ReadsOpenCvImageListRelativeToItsFolder) {
  const auto pairs = PairsFromImageList(kDir + "/stereo_calib.xml");
  ASSERT_EQ(pairs.size(), 13u);
  EXPECT_EQ(std::filesystem::path(pairs[0].left).filename(), "left01.jpg");
  EXPECT_EQ(std::filesystem::path(pairs[0].right).filename(), "right01.jpg");
  for (const auto& p : pairs) EXPECT_TRUE(std::filesystem::exists(p.left)) << p.left;
}

TEST(ImageListTest, GlobsPairInSortedOrder) {
  const auto pairs = PairsFromGlobs(kDir + "/left*.jpg", kDir + "/right*.jpg");
  ASSERT_EQ(pairs.size(), 13u);
  EXPECT_EQ(std::filesystem::path(pairs[9].left).filename(), "left11.jpg");
  EXPECT_EQ(std::filesystem::path(pairs[9].right).filename(), "right11.jpg");
}

TEST(ImageListTest, BadInputNamesTheProblem) {
  EXPECT_THROW(PairsFromGlobs(kDir + "/nothing*.png", kDir + "/right*.jpg"), InputError);
  EXPECT_THROW(PairsFromGlobs(kDir + "/left0*.jpg", kDir + "/right*.jpg"), InputError);
  EXPECT_THROW(PairsFromImageList(kDir + "/missing.xml"), InputError);
  EXPECT_THROW(PairsFromImageList(kDir + "/intrinsics.yml"), InputError);  // no imagelist node
  EXPECT_THROW(ParsePatternSize("9by6", "--pattern"), InputError);
  EXPECT_THROW(ParsePatternSize("1x6", "--pattern"), InputError);
  EXPECT_EQ(ParsePatternSize("9x6", "--pattern").columns, 9);
}

TEST(StereoCalibrationTest, RealPairsGiveSmallRmsAndAPlausibleBaseline) {
  StereoCalibrationOptions options;
  options.pattern = ParsePatternSize("9x6", "test");
  options.pattern.square_mm = 25.0;
  const auto result = CalibrateStereo(PairsFromImageList(kDir + "/stereo_calib.xml"), options);

  EXPECT_GE(result.pairs_used, 10);
  EXPECT_LT(result.left_rms_px, 1.0);
  EXPECT_LT(result.right_rms_px, 1.0);
  EXPECT_LT(result.stereo_rms_px, 1.0);
  EXPECT_FALSE(result.Poor(options.warn_rms_px));

  // The focal length agrees with OpenCV's own calibration of these images (intrinsics.yml).
  cv::FileStorage reference(kDir + "/intrinsics.yml", cv::FileStorage::READ);
  cv::Mat m1, m2;
  reference["M1"] >> m1;
  reference["M2"] >> m2;
  ASSERT_FALSE(m1.empty());
  ASSERT_FALSE(m2.empty());
  EXPECT_NEAR(result.rig.left.camera.fx / m1.at<double>(0, 0), 1.0, 0.05);
  EXPECT_NEAR(result.rig.right.camera.fx / m2.at<double>(0, 0), 1.0, 0.05);
  EXPECT_EQ(result.rig.left.camera.width, 640);
  EXPECT_EQ(result.rig.left.camera.height, 480);

  // A side-by-side pair: the right camera sits along the left camera's x axis (T mostly x, the
  // right camera to the right, so T_x < 0), nearly parallel, a few squares apart.
  const Eigen::Vector3d t = result.rig.right.camera_from_hand.translation();
  EXPECT_LT(t.x(), 0);
  EXPECT_GT(std::abs(t.x()), 5 * std::abs(t.y()));
  EXPECT_GT(std::abs(t.x()), 5 * std::abs(t.z()));
  EXPECT_GT(result.baseline_mm, 1.0 * options.pattern.square_mm);
  EXPECT_LT(result.baseline_mm, 10.0 * options.pattern.square_mm);
  const Eigen::AngleAxisd rotation(result.rig.right.camera_from_hand.linear());
  EXPECT_LT(rotation.angle() * 180 / M_PI, 10.0);
  EXPECT_NO_THROW(result.rig.Validate("test"));
}

TEST(StereoCalibrationTest, WrongPatternIsReportedAsInputError) {
  StereoCalibrationOptions options;
  options.pattern = ParsePatternSize("7x5", "test");
  auto pairs = PairsFromImageList(kDir + "/stereo_calib.xml");
  pairs.resize(3);
  EXPECT_THROW(CalibrateStereo(pairs, options), InputError);
}

}  // namespace
}  // namespace photomodel
