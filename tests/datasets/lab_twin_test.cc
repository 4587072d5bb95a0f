// The lab twin's physics (issue 15): re-placement deformation and its least-squares truth, mixed
// light read by the lux meter, the FCB-IX11A-like camera modes, clipping after white balance, and
// simulation presets with their errors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "datasets/camera_model.h"
#include "datasets/colorimetry.h"
#include "datasets/data_path.h"
#include "datasets/illuminant.h"
#include "datasets/lab_deformation.h"
#include "datasets/natural_light.h"
#include "datasets/simulation_settings.h"
#include "datasets/stereo_simulator.h"
#include "engine/error.h"
#include "engine/pose_json.h"
#include "tests/util/temp_path.h"

namespace photomodel {
namespace {

std::vector<Eigen::Vector2d> RectanglePoints(double w, double h, double step) {
  std::vector<Eigen::Vector2d> points;
  for (double y = -h / 2; y <= h / 2; y += step)
    for (double x = -w / 2; x <= w / 2; x += step) points.emplace_back(x, y);
  return points;
}

TEST(LabDeformationTest, LeastSquaresFitRecoversAKnownRigidMotion) {
  const std::vector<Eigen::Vector2d> a = RectanglePoints(300, 200, 10);
  const PlanarRigid motion{0.3, Eigen::Vector2d(12.5, -7.0)};
  std::vector<Eigen::Vector2d> b;
  for (const auto& p : a) b.push_back(motion.Apply(p));
  const PlanarRigid fit = FitPlanarRigid(a, b);
  EXPECT_NEAR(fit.angle_rad, 0.3, 1e-12);
  EXPECT_NEAR(fit.t.x(), 12.5, 1e-9);
  EXPECT_NEAR(fit.t.y(), -7.0, 1e-9);
  EXPECT_NEAR(RigidResidualRms(fit, a, b), 0.0, 1e-9);
}

TEST(LabDeformationTest, ResidualRmsEqualsTheSettingAndTheFieldIsSmoothAndInvertible) {
  const std::vector<Eigen::Vector2d> points = RectanglePoints(320, 300, 4);
  for (double rms : {5.0, 20.0, 40.0}) {
    const ClothDeformation d(points, DeformationSpec{rms, 400.0}, 7);
    EXPECT_NEAR(d.ResidualRms(), rms, 1e-3 * rms) << rms;
    // Recompute from scratch: the best rigid fit of the deformed points has that residual.
    std::vector<Eigen::Vector2d> deformed;
    for (const auto& p : points) deformed.push_back(d.Deform(p));
    const PlanarRigid fit = FitPlanarRigid(points, deformed);
    EXPECT_NEAR(RigidResidualRms(fit, points, deformed), rms, 1e-3 * rms);
    // The rigid part was removed: the truth's correction is small next to the deformation.
    EXPECT_LT(std::abs(fit.angle_rad), 0.05);
    EXPECT_LT(fit.t.norm(), 0.5 * rms);
    // Undeform inverts Deform (grid interpolation: well under a millimetre).
    for (size_t i = 0; i < points.size(); i += 97)
      EXPECT_LT((d.Undeform(d.Deform(points[i])) - points[i]).norm(), 0.3) << rms;
  }
  // Other seeds, other fields; rms 0 is rigid.
  const ClothDeformation a(points, DeformationSpec{20, 400}, 1), b(points, DeformationSpec{20, 400}, 2);
  EXPECT_GT((a.Deform(points[0]) - b.Deform(points[0])).norm(), 0.1);
  EXPECT_TRUE(ClothDeformation(points, DeformationSpec{0, 400}, 1).IsRigid());
}

SimulationSettings Lab() {
  SimulationSettings s;
  s.cloths = {"No.3"};
  s.light_sources = {"fluorescent", "led"};
  s.lux = {100, 700};
  return s;
}

TEST(LabSimulatorTest, TheTruthIsThePlacementComposedWithTheBestRigidAlignment) {
  SimulationSettings s = Lab();
  StereoSimulator rigid(s);
  EXPECT_EQ(PoseToJson(rigid.TruePose("No.3", 0)), PoseToJson(rigid.PlacementPose("No.3", 0)));
  s.deformation.rms_mm = 20;
  StereoSimulator deformed(s);
  const FrameKey key0{"No.3", Condition{"led", 700}, 0};
  const ClothDeformation& d = *deformed.Deformation(key0);
  EXPECT_NEAR(d.ResidualRms(), 20.0, 0.02);
  // A model point p appears at placement * Deform(p); the truth maps p to placement * BestRigid(p).
  const RigidTransform placement = PoseToTransform(deformed.PlacementPose("No.3", 0));
  const RigidTransform truth = PoseToTransform(deformed.TruePose("No.3", 0));
  const Eigen::Vector2d p(40, -25);
  const Eigen::Vector2d q = d.BestRigid().Apply(p);
  EXPECT_LT((truth * Eigen::Vector3d(p.x(), p.y(), 0) - placement * Eigen::Vector3d(q.x(), q.y(), 0)).norm(), 1e-6);
  // Each repeat is its own re-placement; the frame records the truth.
  EXPECT_GT((deformed.Deformation(FrameKey{"No.3", Condition{"led", 700}, 1})->Deform(p) - d.Deform(p)).norm(), 0.1);
  // Per repeat the cloth lies still while the light changes; per frame each frame is laid anew.
  EXPECT_EQ(deformed.Deformation(FrameKey{"No.3", Condition{"fluorescent", 100}, 0}).get(), &d);
  SimulationSettings per_frame = s;
  per_frame.replace_per_frame = true;
  StereoSimulator anew(per_frame);
  const FrameKey other{"No.3", Condition{"fluorescent", 100}, 0};
  EXPECT_GT((anew.Deformation(key0)->Deform(p) - anew.Deformation(other)->Deform(p)).norm(), 0.1);
  EXPECT_NE(PoseToJson(anew.TruePose(key0)), PoseToJson(anew.TruePose(other)));
  EXPECT_NEAR(anew.Deformation(other)->ResidualRms(), 20.0, 0.02);
  const StereoFrame frame = deformed.RenderFrame(FrameKey{"No.3", Condition{"led", 700}, 0});
  ASSERT_TRUE(frame.meta.ground_truth.has_value());
  EXPECT_EQ(PoseToJson(*frame.meta.ground_truth), PoseToJson(deformed.TruePose("No.3", 0)));
}

TEST(LabSimulatorTest, TheLuxMeterReadsLampPlusAmbientAndTheLampIsDimmed) {
  SimulationSettings s = Lab();
  s.ambient.lux = 50;
  s.ambient.cct_k = 6500;
  StereoSimulator sim(s);
  for (double lux : {100.0, 700.0}) {
    const Spectrum e = sim.Irradiance(Condition{"fluorescent", lux});
    EXPECT_NEAR(IlluminanceLux(e), lux, 1e-9 * lux);
    const StereoFrame f = sim.RenderFrame(FrameKey{"No.3", Condition{"fluorescent", lux}, 0});
    EXPECT_NEAR(f.meta.extra["lamp_lux"].get<double>() + f.meta.extra["ambient_lux"].get<double>(),
                lux, 1e-9);
    EXPECT_NEAR(f.meta.extra["ambient_lux"].get<double>(), 50.0, 1e-12);  // spread 0
  }
  // With a spread, the ambient level differs from frame to frame, around its mean.
  s.ambient.spread = 0.3;
  StereoSimulator varying(s);
  const double a = varying.AmbientLux("frame/a"), b = varying.AmbientLux("frame/b");
  EXPECT_NE(a, b);
  EXPECT_GT(a, 5.0);
  EXPECT_LT(a, 500.0);
  // The ambient adds light of another colour: the picture under 100 lx changes.
  SimulationSettings dark = Lab();
  StereoSimulator no_ambient(dark);
  const FrameKey key{"No.3", Condition{"led", 100}, 0};
  EXPECT_GT(cv::norm(no_ambient.RenderFrame(key).left_rgb, sim.RenderFrame(key).left_rgb, cv::NORM_L1), 0.0);
}

TEST(LabCameraTest, DaylightAt6504KHasTheChromaticityOfD65) {
  const Eigen::Vector2d d = Chromaticity(SpectrumToXyz(DaylightSpd(6504)));
  const Eigen::Vector2d d65 = Chromaticity(SpectrumToXyz(LoadIlluminant("D65", "test")));
  EXPECT_NEAR(d.x(), d65.x(), 1e-3);
  EXPECT_NEAR(d.y(), d65.y(), 1e-3);
  // Planck at 2856 K is illuminant A.
  const Eigen::Vector2d p = Chromaticity(SpectrumToXyz(PlanckSpd(2856)));
  EXPECT_NEAR(p.x(), 0.4476, 1e-3);
  EXPECT_NEAR(p.y(), 0.4074, 1e-3);
  EXPECT_THROW(LoadIlluminant("daylight:3000", "test"), InputError);  // CIE daylight: 4000 K up
  EXPECT_THROW(LoadIlluminant("planck:hot", "test"), InputError);
}

cv::Mat Uniform(const CameraModel& camera, const Spectrum& spd, double lux, double reflectance) {
  const Eigen::Vector3d e = camera.ElectronsPerMs(ScaleToLux(spd, lux), Spectrum::Constant(reflectance));
  return cv::Mat(32, 32, CV_32FC3, cv::Scalar(e[0], e[1], e[2]));
}

TEST(LabCameraTest, AutoWhiteBalanceIsLimitedTo3000To7500K) {
  SimCameraSettings s;
  s.white_balance = WhiteBalanceMode::kAuto;
  s.noise = false;
  const CameraModel camera(s);
  double cct = 0;
  camera.Meter(Uniform(camera, PlanckSpd(2000), 300, 0.5));
  EXPECT_NEAR(camera.Meter(Uniform(camera, PlanckSpd(2000), 300, 0.5)).white_cct_k, 3000, 1);
  EXPECT_NEAR(camera.Meter(Uniform(camera, PlanckSpd(15000), 300, 0.5)).white_cct_k, 7500, 1);
  const ExposureInfo inside = camera.Meter(Uniform(camera, PlanckSpd(4500), 300, 0.5));
  EXPECT_NEAR(inside.white_cct_k, 4500, 40);
  // Inside the range a grey under a Planckian light is made neutral.
  const Eigen::Vector3d white = camera.WhiteResponse(PlanckSpd(4500));
  const Eigen::Vector3d balanced = white.cwiseProduct(camera.AutoWhiteGains(white, &cct));
  EXPECT_NEAR(balanced[0] / balanced[1], 1.0, 0.01);
  EXPECT_NEAR(balanced[2] / balanced[1], 1.0, 0.01);
  // A strongly green picture (the sheet) cannot push it off the Planckian locus.
  const Eigen::Vector3d green_gains = camera.AutoWhiteGains(Eigen::Vector3d(0.2, 1.0, 0.2), &cct);
  EXPECT_GE(cct, 3000 - 1);
  EXPECT_LE(cct, 7500 + 1);
  EXPECT_LT(green_gains[0], 4.0);
}

TEST(LabCameraTest, ClippedWhitesStayWhiteAfterWhiteBalance) {
  SimCameraSettings s;
  s.noise = false;
  s.blur_px = 0;
  s.white_balance = WhiteBalanceMode::kFixed;
  s.white_balance_gains = Eigen::Vector3d(1.6, 1.0, 2.1);
  const CameraModel camera(s);
  ExposureInfo info;
  info.white_balance_gains = s.white_balance_gains;
  const cv::Mat raw(4, 4, CV_32FC3, cv::Scalar(1.0, 1.0, 1.0));  // every channel at full scale
  const cv::Vec3b out = camera.Develop(raw, info).at<cv::Vec3b>(1, 1);
  EXPECT_EQ(out, cv::Vec3b(255, 255, 255));
  // Only green saturated, red and blue a little below: still no magenta cast beyond white.
  const cv::Mat partly(4, 4, CV_32FC3, cv::Scalar(0.9, 1.0, 0.8));
  const cv::Vec3b p = camera.Develop(partly, info).at<cv::Vec3b>(1, 1);
  EXPECT_EQ(p, cv::Vec3b(255, 255, 255));
}

TEST(LabCameraTest, ChromaBlurSmoothsColourAlongTheLineAndKeepsUniformAreas) {
  SimCameraSettings s;
  s.noise = false;
  s.blur_px = 0;
  s.color_matrix = false;
  s.white_balance = WhiteBalanceMode::kFixed;
  ExposureInfo info;
  cv::Mat raw(8, 40, CV_32FC3, cv::Scalar(0.5, 0.1, 0.1));           // red...
  raw(cv::Rect(20, 0, 20, 8)).setTo(cv::Scalar(0.1, 0.1, 0.5));      // ...then blue
  const cv::Mat sharp = CameraModel(s).Develop(raw, info);
  s.chroma_blur_px = 2.0;
  const cv::Mat soft = CameraModel(s).Develop(raw, info);
  EXPECT_LE(cv::norm(sharp.col(2), soft.col(2), cv::NORM_INF), 1.0);    // far from the edge: same
  EXPECT_GT(cv::norm(sharp.col(19), soft.col(19), cv::NORM_INF), 10.0);  // at the edge: mixed
  EXPECT_LE(cv::norm(sharp.row(3), soft.row(3) , cv::NORM_INF), 255.0);
}

TEST(LabCameraTest, FullAutoClosesTheIrisWhenBrightAndAddsGainWhenDark) {
  SimCameraSettings s;
  s.f_number = 1.8;
  s.exposure_mode = ExposureMode::kFullAuto;
  s.max_gain_db = 28;
  s.noise = false;
  const CameraModel camera(s);
  const ExposureInfo bright = camera.Meter(Uniform(camera, LoadIlluminant("FL11", "t"), 1300, 0.3));
  EXPECT_NEAR(bright.exposure_ms, 16.7, 1e-9);  // the shutter stays at 1/60 s
  EXPECT_GT(bright.f_number, 2.5);
  EXPECT_EQ(bright.gain_db, 0.0);
  const ExposureInfo dark = camera.Meter(Uniform(camera, LoadIlluminant("FL11", "t"), 2, 0.3));
  EXPECT_EQ(dark.f_number, 1.8);
  EXPECT_GT(dark.gain_db, 10.0);
  // Whatever the iris, the mean level reaches the target.
  Rng rng(1);
  for (double lux : {100.0, 1300.0}) {
    const cv::Mat e = Uniform(camera, LoadIlluminant("FL11", "t"), lux, 0.3);
    const ExposureInfo info = camera.Meter(e);
    const cv::Mat raw = camera.Expose(e, info, 1.0, rng);
    const cv::Vec3f v = raw.at<cv::Vec3f>(3, 3);
    const Eigen::Vector3d& g = info.white_balance_gains;
    const double level = (v[0] * g[0] + v[1] * g[1] + v[2] * g[2]) / 3 / g.minCoeff();
    EXPECT_NEAR(level, 0.18, 0.002) << lux;
  }
}

TEST(LabCameraTest, MinimumIlluminationMatchesTheDatasheet) {
  SimCameraSettings s;
  s.f_number = 1.8;
  s.max_gain_db = 28;
  s.min_illumination_lux = 1.5;
  s.noise = false;
  s.blur_px = 0;
  const CameraModel camera(s);
  ExposureInfo info;
  info.exposure_ms = 1000.0 / 60.0;
  info.gain_db = 28;
  Rng rng(1);
  const cv::Mat raw =
      camera.Expose(Uniform(camera, PlanckSpd(3200), 1.5, 0.899), info, 1.0, rng);
  EXPECT_NEAR(raw.at<cv::Vec3f>(2, 2)[1], std::pow((0.5 + 0.099) / 1.099, 1 / 0.45), 1e-4);
  // The FCB-IX11A class: at 100 lx a mid-grey scene needs only a few dB of gain at 1/60 s.
  SimCameraSettings fa = s;
  fa.exposure_mode = ExposureMode::kFullAuto;
  const CameraModel full_auto(fa);
  const ExposureInfo at100 = full_auto.Meter(Uniform(full_auto, LoadIlluminant("FL11", "t"), 100, 0.2));
  EXPECT_LT(at100.gain_db, 6.0);
}

TEST(LabCameraTest, OnePushBalancesTheLabLightWithItsAmbient) {
  SimulationSettings s = Lab();
  s.ambient.lux = 80;
  s.camera.white_balance = WhiteBalanceMode::kOnePush;
  s.camera.noise = false;
  StereoSimulator sim(s);
  const Spectrum lab = sim.Irradiance(Condition{"fluorescent", 700});
  const Eigen::Vector3d white = sim.Camera(0).WhiteResponse(lab);
  const ExposureInfo info = sim.Camera(0).Meter(cv::Mat(8, 8, CV_32FC3, cv::Scalar(white[0], white[1], white[2])));
  const Eigen::Vector3d balanced = white.cwiseProduct(info.white_balance_gains);
  EXPECT_NEAR(balanced[0] / balanced[1], 1.0, 1e-9);
  EXPECT_NEAR(balanced[2] / balanced[1], 1.0, 1e-9);
  // ... which is not FL11 alone: the daylight shifts it.
  const Eigen::Vector3d fl11 = sim.Camera(0).GainsForWhite(LoadIlluminant("FL11", "t"));
  EXPECT_GT(std::abs(fl11[2] - info.white_balance_gains[2]), 1e-3);
}

TEST(LabCameraTest, OnePushUnderEachLampBalancesEveryLampItsOwnWay) {
  SimulationSettings s = Lab();
  s.ambient.lux = 80;
  s.camera.white_balance = WhiteBalanceMode::kOnePush;
  s.camera.one_push_light = kOnePushEachLamp;
  s.camera.one_push_lux = 400;
  s.camera.noise = false;
  StereoSimulator sim(s);
  const CameraModel& camera = sim.Camera(0);
  ASSERT_TRUE(camera.OnePushEachLamp());
  std::map<std::string, Eigen::Vector3d> gains;
  for (const std::string lamp : {"fluorescent", "led"}) {
    SCOPED_TRACE(lamp);
    // A white card under the lamp at the push's level (plus the mean daylight) comes out neutral.
    const Eigen::Vector3d white = camera.WhiteResponse(sim.Irradiance(Condition{lamp, 400}));
    const ExposureInfo info =
        camera.Meter(cv::Mat(8, 8, CV_32FC3, cv::Scalar(white[0], white[1], white[2])), lamp);
    const Eigen::Vector3d balanced = white.cwiseProduct(info.white_balance_gains);
    EXPECT_NEAR(balanced[0] / balanced[1], 1.0, 1e-9);
    EXPECT_NEAR(balanced[2] / balanced[1], 1.0, 1e-9);
    gains[lamp] = info.white_balance_gains;
  }
  EXPECT_GT((gains["fluorescent"] - gains["led"]).norm(), 0.05);  // the two lamps' whites differ
  // A picture without its lamp's name is a programming error for such a camera.
  EXPECT_THROW(camera.Meter(cv::Mat(8, 8, CV_32FC3, cv::Scalar(1, 1, 1))), std::logic_error);
  // A push under a light the lab does not have is named, with the alternative.
  s.camera.one_push_light = "halogen";
  try {
    StereoSimulator unknown(s);
    ADD_FAILURE() << "an unknown one-push light was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"halogen\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("each_lamp"), std::string::npos) << e.what();
  }
}

Json Parse(const std::string& text) { return ParseJsonText(text, "spec.json"); }

TEST(SimulationPresetTest, PaperLabLoadsAndOverridesMergeKeyByKey) {
  const Json spec = Parse(R"({"preset": "paper_lab", "repeats": 2,
                              "camera": {"exposure": {"max_gain_db": 20}}})");
  const SimulationSettings s = SimulationSettingsFromJson(JsonReader(spec, "spec.json"), "");
  EXPECT_EQ(s.preset, "paper_lab");
  EXPECT_EQ(s.repeats, 2);                                     // overridden
  EXPECT_GT(s.deformation.rms_mm, 0);                          // from the preset
  EXPECT_GT(s.ambient.lux, 0);
  EXPECT_EQ(s.camera.exposure_mode, ExposureMode::kFullAuto);  // kept beside the override
  EXPECT_EQ(s.camera.max_gain_db, 20);
  // The plain defaults stay the clean, rigid lab.
  const SimulationSettings plain = SimulationSettingsFromJson(JsonReader(Parse("{}"), "spec.json"), "");
  EXPECT_EQ(plain.deformation.rms_mm, 0);
  EXPECT_EQ(plain.ambient.lux, 0);
  EXPECT_EQ(plain.repeats, 1);
  // The resolved settings read back to the same.
  const Json resolved = SimulationSettingsToJson(s);
  EXPECT_EQ(SimulationSettingsToJson(SimulationSettingsFromJson(JsonReader(resolved, "r.json"), "")), resolved);
}

std::string ErrorOf(const Json& spec) {
  try {
    SimulationSettingsFromJson(JsonReader(spec, "spec.json"), "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SimulationPresetTest, UnknownPresetsAndBadOverridesAreNamed) {
  const std::string unknown = ErrorOf(Parse(R"({"preset": "paper_lb"})"));
  EXPECT_NE(unknown.find("spec.json: preset"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown simulation preset"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean \"paper_lab\""), std::string::npos) << unknown;
  const std::string bad_override = ErrorOf(Parse(R"({"preset": "paper_lab", "ambient": {"luxx": 3}})"));
  EXPECT_NE(bad_override.find("spec.json: ambient"), std::string::npos) << bad_override;
  EXPECT_NE(bad_override.find("luxx"), std::string::npos) << bad_override;
  EXPECT_NE(ErrorOf(Parse(R"({"preset": "../paper_lab"})")).find("unknown simulation preset"),
            std::string::npos);
  // A one-push under a light the lab lacks is refused when read, at the camera that has it.
  const std::string push = ErrorOf(Parse(
      R"({"preset": "paper_lab", "model_camera_settings": {"white_balance": {"one_push": {"light_source": "sun"}}}})"));
  EXPECT_NE(push.find("spec.json: model_camera_settings.white_balance.one_push.light_source"),
            std::string::npos)
      << push;
  EXPECT_NE(push.find("\"each_lamp\""), std::string::npos) << push;
  EXPECT_EQ(
      ErrorOf(Parse(
          R"({"camera": {"white_balance": {"mode": "one_push", "one_push": {"light_source": "each_lamp"}}}})")),
      "");
}

// A data root of its own whose presets are broken, the rest of the data borrowed by links.
class BrokenPresetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    original_ = DataRoot();
    root_ = testing::ProcessTempPath("lab_twin_presets");
    std::filesystem::create_directories(root_ / "datasets" / "presets");
    for (const char* d : {"spectra", "cloths"})
      std::filesystem::create_directory_symlink(std::filesystem::path(original_) / "datasets" / d,
                                                root_ / "datasets" / d);
    Write("typo.json", R"({"description": "x", "provenance": {}, "simulate": {"repeets": 3}})");
    Write("noprov.json", R"({"description": "x", "simulate": {}})");
    Write("extra.json", R"({"description": "x", "provenance": {}, "simulate": {}, "fitted": true})");
    setenv("PHOTOMODEL_DATA_DIR", root_.c_str(), 1);
  }
  void TearDown() override {
    unsetenv("PHOTOMODEL_DATA_DIR");
    std::filesystem::remove_all(root_);
  }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(root_ / "datasets" / "presets" / name) << text;
  }
  std::string original_;
  std::filesystem::path root_;
};

TEST_F(BrokenPresetTest, ErrorsInAPresetFileNameTheFileAndTheField) {
  const std::string typo = ErrorOf(Parse(R"({"preset": "typo"})"));
  EXPECT_NE(typo.find("typo.json: simulate"), std::string::npos) << typo;
  EXPECT_NE(typo.find("repeets"), std::string::npos) << typo;
  EXPECT_NE(typo.find("repeats"), std::string::npos) << typo;  // the suggestion
  const std::string noprov = ErrorOf(Parse(R"({"preset": "noprov"})"));
  EXPECT_NE(noprov.find("noprov.json"), std::string::npos) << noprov;
  EXPECT_NE(noprov.find("provenance"), std::string::npos) << noprov;
  const std::string extra = ErrorOf(Parse(R"({"preset": "extra"})"));
  EXPECT_NE(extra.find("extra.json"), std::string::npos) << extra;
  EXPECT_NE(extra.find("fitted"), std::string::npos) << extra;
}

// A fitted preset's provenance names its table and parameter set relative to the data root, so it
// stays right in another checkout; a file elsewhere keeps its path.
TEST(DataRelativePathTest, InsideTheDataRootRelativeElsewhereUnchanged) {
  const std::string table = DataPath("reports/data/paper_tables.json");
  EXPECT_EQ(DataRelativePath(table), "reports/data/paper_tables.json");
  EXPECT_EQ(DataRelativePath(DataRoot() + "/datasets/../reports/data/paper_tables.json"),
            "reports/data/paper_tables.json");
  const std::string outside = (std::filesystem::temp_directory_path() / "my_lab.csv").string();
  EXPECT_EQ(DataRelativePath(outside), outside);
}

}  // namespace
}  // namespace photomodel
