#include "datasets/camera_model.h"

#include <gtest/gtest.h>

#include "datasets/colorimetry.h"
#include "datasets/illuminant.h"
#include "datasets/reflectance_basis.h"
#include "datasets/stereo_simulator.h"
#include "engine/error.h"

namespace photomodel {
namespace {

cv::Mat UniformElectrons(const CameraModel& camera, const std::string& spd, double lux,
                         double reflectance, int size = 64) {
  const Eigen::Vector3d e = camera.ElectronsPerMs(ScaleToLux(LoadIlluminant(spd, "test"), lux),
                                                  Spectrum::Constant(reflectance));
  return cv::Mat(size, size, CV_32FC3, cv::Scalar(e[0], e[1], e[2]));
}

SimCameraSettings FixedNoiseless() {
  SimCameraSettings s;
  s.exposure_mode = ExposureMode::kFixed;
  s.exposure_ms = 10;
  s.noise = false;
  s.blur_px = 0;
  return s;
}

TEST(CameraModelTest, ElectronCountsArePlausibleForASmallCcd) {
  const CameraModel camera(SimCameraSettings{});
  // A white sheet at 700 lx, 1/60 s, f/2, 5.6 um pixels: of the order of 10^4 electrons in green.
  const Eigen::Vector3d e = camera.ElectronsPerMs(ScaleToLux(LoadIlluminant("FL11", "test"), 700),
                                                  Spectrum::Constant(1.0)) *
                            16.7;
  EXPECT_GT(e[1], 5e3);
  EXPECT_LT(e[1], 2e5);
}

TEST(CameraModelTest, DoublingLuxDoublesTheLinearSignalUntilClipping) {
  const CameraModel camera(FixedNoiseless());
  Rng rng(1);
  ExposureInfo info;
  info.exposure_ms = 10;
  double previous = -1;
  bool clipped = false;
  for (double lux = 25; lux <= 12800; lux *= 2) {
    const cv::Mat raw = camera.Expose(UniformElectrons(camera, "LED-B3", lux, 0.5), info, 1.0, rng);
    const double g = raw.at<cv::Vec3f>(10, 10)[1];
    if (previous > 0 && !clipped) {
      if (g >= 1.0 - 1e-6) {
        clipped = true;  // full well reached: stays at full scale
      } else {
        EXPECT_NEAR(g / previous, 2.0, 1e-4) << lux << " lx";
      }
    }
    if (clipped) {
      EXPECT_NEAR(g, 1.0, 1e-6) << lux << " lx";
    }
    previous = g;
  }
  EXPECT_TRUE(clipped) << "the sweep should reach the full well";
}

TEST(CameraModelTest, NoiseVarianceFollowsTheShotNoiseLaw) {
  SimCameraSettings s = FixedNoiseless();
  s.noise = true;
  s.read_noise_e = 0;
  s.full_well_e = 1e6;  // no clipping
  const CameraModel camera(s);
  ExposureInfo info;
  info.exposure_ms = 1.0;
  for (double mean_e : {100.0, 400.0, 1600.0, 6400.0}) {
    cv::Mat electrons(200, 200, CV_32FC3, cv::Scalar::all(mean_e));
    Rng rng(7);
    const cv::Mat raw = camera.Expose(electrons, info, 1.0, rng);
    cv::Scalar mean, sd;
    cv::meanStdDev(raw.reshape(1), mean, sd);
    const double mean_count = mean[0] * s.full_well_e,
                 var_count = sd[0] * sd[0] * s.full_well_e * s.full_well_e;
    EXPECT_NEAR(mean_count / mean_e, 1.0, 0.01) << mean_e;
    EXPECT_NEAR(var_count / mean_e, 1.0, 0.05) << mean_e;  // Poisson: variance = mean
  }
  // Read noise adds its variance.
  s.read_noise_e = 20;
  const CameraModel with_read(s);
  cv::Mat electrons(200, 200, CV_32FC3, cv::Scalar::all(400.0));
  Rng rng(9);
  cv::Scalar mean, sd;
  cv::meanStdDev(with_read.Expose(electrons, info, 1.0, rng).reshape(1), mean, sd);
  EXPECT_NEAR(sd[0] * sd[0] * s.full_well_e * s.full_well_e / (400.0 + 400.0), 1.0, 0.05);
}

TEST(CameraModelTest, AutoExposureHoldsTheMeanLevelWhileNoiseGrowsAtLowLux) {
  SimulationSettings settings;
  settings.cloths = {"No.1"};
  settings.lux = {100, 400, 700, 1000, 1300};
  StereoSimulator simulator(settings);
  std::vector<double> means, noise;
  for (double lux : settings.lux) {
    const StereoFrame frame = simulator.RenderFrame(FrameKey{"No.1", Condition{"led", lux}, 0});
    cv::Scalar m = cv::mean(frame.left_rgb);
    means.push_back((m[0] + m[1] + m[2]) / 3);
    // Noise on a uniform stretch of the sheet (top-left corner).
    cv::Scalar mean, sd;
    std::vector<cv::Mat> planes;
    cv::split(frame.left_rgb(cv::Rect(4, 4, 60, 60)), planes);
    cv::meanStdDev(planes[1], mean, sd);
    noise.push_back(sd[0]);
  }
  for (size_t i = 0; i < means.size(); ++i) {
    EXPECT_NEAR(means[i] / means[2], 1.0, 0.05) << settings.lux[i] << " lx";
  }
  EXPECT_GT(noise[0], 1.5 * noise[4]) << "noise at 100 lx vs 1300 lx";
  EXPECT_GE(noise[0], noise[2]);
}

TEST(CameraModelTest, SettingsRejectUnknownKeysWithSuggestion) {
  const Json j =
      ParseJsonText(R"({"exposure": {"mode": "auto", "max_exposure_msec": 10}})", "spec.json");
  try {
    SimCameraSettingsFromJson(JsonReader(j, "spec.json", "camera"));
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("camera.exposure"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean \"max_exposure_ms\""), std::string::npos) << what;
  }
}

TEST(CameraModelTest, CalibratedWhiteBalanceMakesWhiteNeutralUnderTheReference) {
  SimCameraSettings s = FixedNoiseless();
  s.white_balance_reference = "LED-B3";
  const CameraModel camera(s);
  const ExposureInfo info = camera.Meter(UniformElectrons(camera, "LED-B3", 300, 0.6));
  Rng rng(1);
  const cv::Mat out = camera.Develop(
      camera.Expose(UniformElectrons(camera, "LED-B3", 300, 0.6), info, 1.0, rng), info);
  const cv::Vec3b p = out.at<cv::Vec3b>(5, 5);
  EXPECT_LE(std::abs(p[0] - p[1]), 1);
  EXPECT_LE(std::abs(p[2] - p[1]), 1);
}

}  // namespace
}  // namespace photomodel
