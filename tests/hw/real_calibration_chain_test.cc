// The real-calibration chain of issue 13: OpenCV's real chessboard pairs -> `CalibrateStereo`
// (a rig with the lenses' real distortion, 5 or 8 coefficients) -> a cloth rendered through that
// rig -> its photo-model -> a GA recognition. Before the distortion fix every step after the
// calibration failed (cv::undistort aliasing) or, for 8 coefficients, silently dropped k4-k6.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/estimator.h"
#include "engine/optim/genetic_algorithm.h"
#include "engine/synthetic_scene.h"
#include "hw/calibration/stereo_calibration.h"

namespace photomodel {
namespace {

const std::string kDir = std::string(PHOTOMODEL_TEST_DATA_DIR) + "/opencv-stereo-calib";

StereoRig CalibratedRig(int coefficients) {
  StereoCalibrationOptions options;
  options.pattern = ParsePatternSize("9x6", "test");
  options.pattern.square_mm = 25.0;
  options.distortion_coefficients = coefficients;
  return CalibrateStereo(PairsFromImageList(kDir + "/stereo_calib.xml"), options).rig;
}

class RealCalibrationChainTest : public ::testing::TestWithParam<int> {};

TEST_P(RealCalibrationChainTest, RecognisesAClothSeenThroughTheRealLenses) {
  const StereoRig rig = CalibratedRig(GetParam());
  ASSERT_EQ(rig.left.camera.distortion.size(), static_cast<size_t>(GetParam()));
  ASSERT_TRUE(rig.left.camera.HasDistortion());

  const PlanarCloth shirt = DemoShirt();
  const ModelImagePair model_images =
      RenderIdealModelImages(DefaultModelCamera(), shirt, DefaultBackgroundRgb());
  const PhotoModel model = BuildPhotoModel(model_images.background_rgb, model_images.cloth_rgb,
                                           DefaultModelCamera(), ModelOptions{});
  // The hand frame is the left camera. The cloth sits far off-centre, towards the images' corner,
  // where these lenses displace it by several pixels; turned by 25 deg.
  const double half_baseline = 0.5 * rig.right.camera_from_hand.inverse().translation().x();
  const Pose truth = PoseFromEulerDeg(half_baseline + 140, 90, 685, 25);
  const StereoFrame frame = RenderIdealStereoFrame(rig, shirt, truth, DefaultBackgroundRgb());

  // Undistorted once, the distorted frame scores at the truth as well as a frame taken through
  // the same rig without distortion; read as if undistorted, it scores clearly worse.
  const FitnessOptions fitness_options;
  StereoRig ideal_rig = rig;
  ideal_rig.left.camera = rig.left.camera.WithoutDistortion();
  ideal_rig.right.camera = rig.right.camera.WithoutDistortion();
  const StereoFrame ideal_frame = RenderIdealStereoFrame(ideal_rig, shirt, truth, DefaultBackgroundRgb());
  const auto f_at_truth = [&](const StereoRig& r, const StereoFrame& f) {
    const PreparedFrame prepared = PrepareFrame(r, f.left_rgb, f.right_rgb, fitness_options.hue);
    return FitnessEvaluator(model, prepared, fitness_options).F(truth);
  };
  const double f_distorted = f_at_truth(rig, frame);
  const double f_ideal = f_at_truth(ideal_rig, ideal_frame);
  const double f_ignoring_distortion = f_at_truth(ideal_rig, frame);
  EXPECT_NEAR(f_distorted, f_ideal, 0.03 * f_ideal);
  EXPECT_LT(f_ignoring_distortion, f_distorted - 0.1);

  GaOptions ga;
  ga.population = 100;
  ga.max_generations = 300;
  GeneticAlgorithm optimizer(ga);
  SearchSpace space = SearchSpace::PaperDefault();
  for (Pose* bound : {&space.lower, &space.upper}) {
    bound->x_mm += truth.x_mm;
    bound->y_mm += truth.y_mm;
  }
  const EstimateResult result = EstimatePose(model, rig, frame.left_rgb, frame.right_rgb,
                                             fitness_options, optimizer, space, 11);
  const Pose& best = result.summary.best_pose;
  EXPECT_LE(std::hypot(best.x_mm - truth.x_mm, best.y_mm - truth.y_mm), 5.0) << ToString(best);
  EXPECT_LE(std::abs(InPlaneErrorDeg(best, truth)), 2.0) << ToString(best);
  EXPECT_GE(result.best.f, 0.9 * f_distorted);
  std::printf("%d coefficients: F at truth %.4f (ideal lens %.4f, distortion ignored %.4f); best F %.4f, "
              "x-y error %.2f mm, in-plane %.2f deg, te %.2f mm, re %.2f deg\n",
              GetParam(), f_distorted, f_ideal, f_ignoring_distortion, result.best.f,
              std::hypot(best.x_mm - truth.x_mm, best.y_mm - truth.y_mm), InPlaneErrorDeg(best, truth),
              TranslationErrorMm(best, truth), RotationErrorDeg(best, truth));
}

INSTANTIATE_TEST_SUITE_P(PlumbBobAndRational, RealCalibrationChainTest, ::testing::Values(5, 8));

}  // namespace
}  // namespace photomodel
