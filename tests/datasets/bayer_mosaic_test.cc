// The Bayer colour filter array of the simulated camera: the mosaic's layout against OpenCV's
// pattern names, a noiseless uniform field unchanged by mosaic and demosaicing, the noise it
// averages away, and its JSON key.
#include "datasets/bayer_mosaic.h"

#include <gtest/gtest.h>

#include "datasets/camera_model.h"
#include "datasets/colorimetry.h"
#include "datasets/illuminant.h"
#include "engine/error.h"

namespace photomodel {
namespace {

TEST(BayerMosaicTest, RggbLayoutDemosaicsBackToTheColourForBothMethods) {
  const float colour[3] = {0.9f, 0.45f, 0.15f};
  cv::Mat mosaic(12, 12, CV_32FC1);
  for (int y = 0; y < mosaic.rows; ++y)
    for (int x = 0; x < mosaic.cols; ++x) mosaic.at<float>(y, x) = colour[RggbChannel(x, y)];
  EXPECT_EQ(RggbChannel(0, 0), 0);
  EXPECT_EQ(RggbChannel(1, 0), 1);
  EXPECT_EQ(RggbChannel(0, 1), 1);
  EXPECT_EQ(RggbChannel(1, 1), 2);
  for (BayerDemosaic method : {BayerDemosaic::kBilinear, BayerDemosaic::kEdgeAware}) {
    const cv::Mat rgb = DemosaicRggb(mosaic, method);
    ASSERT_EQ(rgb.type(), CV_32FC3);
    for (const cv::Point p : {cv::Point(4, 4), cv::Point(5, 4), cv::Point(4, 5), cv::Point(5, 5)})
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(rgb.at<cv::Vec3f>(p)[c], colour[c], 2e-5) << ToString(method) << " " << p << " channel " << c;
  }
}

SimCameraSettings FixedCamera(bool noise, BayerDemosaic bayer) {
  SimCameraSettings s;
  s.exposure_mode = ExposureMode::kFixed;
  s.exposure_ms = 10;
  s.noise = noise;
  s.blur_px = 0;
  s.bayer = bayer;
  return s;
}

// Camera RGB of a grey card under FL11 at `lux` over a 32 x 32 field.
cv::Mat Exposed(const SimCameraSettings& settings, double lux, uint64_t seed) {
  const CameraModel camera(settings);
  const Eigen::Vector3d e = camera.ElectronsPerMs(ScaleToLux(LoadIlluminant("FL11", "test"), lux),
                                                  Spectrum::Constant(0.5));
  const cv::Mat field(32, 32, CV_32FC3, cv::Scalar(e[0], e[1], e[2]));
  ExposureInfo info;
  info.exposure_ms = 10;
  Rng rng(seed);
  return camera.Expose(field, info, 1.0, rng);
}

TEST(BayerMosaicTest, NoiselessUniformFieldIsTheSameWithAndWithoutTheMosaic) {
  const cv::Mat plain = Exposed(FixedCamera(false, BayerDemosaic::kNone), 300, 1);
  const cv::Mat mosaic = Exposed(FixedCamera(false, BayerDemosaic::kBilinear), 300, 1);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(mosaic.at<cv::Vec3f>(16, 16)[c], plain.at<cv::Vec3f>(16, 16)[c], 2e-5) << c;
}

TEST(BayerMosaicTest, DemosaicingAveragesAwayPartOfTheRedAndBlueNoise) {
  // Red and blue are measured at 1 photosite in 4 and interpolated from 2 or 4 neighbours
  // elsewhere, so their pixel-to-pixel spread falls (their noise becomes correlated instead).
  cv::Scalar mean_plain, sd_plain, mean_bayer, sd_bayer;
  cv::meanStdDev(Exposed(FixedCamera(true, BayerDemosaic::kNone), 100, 7)(cv::Rect(4, 4, 24, 24)),
                 mean_plain, sd_plain);
  cv::meanStdDev(Exposed(FixedCamera(true, BayerDemosaic::kBilinear), 100, 7)(cv::Rect(4, 4, 24, 24)),
                 mean_bayer, sd_bayer);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean_bayer[c], mean_plain[c], 0.05 * mean_plain[c]) << c;
  EXPECT_LT(sd_bayer[0], 0.8 * sd_plain[0]);
  EXPECT_LT(sd_bayer[2], 0.8 * sd_plain[2]);
}

TEST(BayerMosaicTest, JsonKeyRoundTripsAndUnknownMethodsAreRefused) {
  const Json json = SimCameraSettingsToJson(FixedCamera(true, BayerDemosaic::kEdgeAware));
  EXPECT_EQ(json.at("bayer"), "edge_aware");
  EXPECT_EQ(SimCameraSettingsFromJson(JsonReader(json, "camera")).bayer, BayerDemosaic::kEdgeAware);
  EXPECT_EQ(SimCameraSettingsFromJson(JsonReader(Json::object(), "camera")).bayer, BayerDemosaic::kNone);
  try {
    SimCameraSettingsFromJson(JsonReader(Json{{"bayer", "vng"}}, "spec.json", "camera"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bayer"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("edge_aware"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace photomodel
