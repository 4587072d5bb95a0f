// A capture session end to end over image-sequence "cameras" into the dataset format, which the
// dataset reader then validates and reads; an interrupted session (the left camera runs out of
// frames) leaves a valid partial dataset that the next run completes.
#include "hw/session/capture_session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "datasets/dataset_frame_source.h"
#include "datasets/dataset_manifest.h"
#include "datasets/image_io.h"
#include "engine/error.h"
#include "engine/synthetic_scene.h"

namespace photomodel {
namespace {

namespace fs = std::filesystem;

class CaptureSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("photomodel_hw_session_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "cams");
    SaveRig(DefaultRig(), (dir_ / "rig.json").string());
    SaveModelCamera(DefaultModelCamera(), (dir_ / "model_camera.json").string());
    WriteFrames("left", 4);
    WriteFrames("right", 4);
    WriteFrames("model", 4);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void WriteFrames(const std::string& name, int count) {
    for (int i = 0; i < 10; ++i)
      fs::remove(dir_ / "cams" / (name + "_0" + std::to_string(i) + ".png"));
    for (int i = 0; i < count; ++i) {
      WriteImage(
          (dir_ / "cams" / (name + "_0" + std::to_string(i) + ".png")).string(),
          cv::Mat(480, 640, CV_8UC3, cv::Scalar(20 * i + (name == "left" ? 1 : 2), 100, 50)));
    }
  }

  std::string WriteSession(bool prompt, bool arm) {
    Json session = {
        {"format", "photomodel.capture_session"},
        {"version", 1},
        {"description", "test session"},
        {"cameras",
         {{"left", {{"source", "images:cams/left_%02d.png"}, {"settings", {{"exposure", 100}}}}},
          {"right", {{"source", "cams/right_%02d.png"}}},
          {"model", {{"source", "cams/model_%02d.png"}}}}},
        {"rig", "rig.json"},
        {"model_camera", "model_camera.json"},
        {"cloths", {"No.1", "No.2"}},
        {"model_condition", {{"light_source", "fluorescent"}, {"lux", 700}}},
        {"conditions",
         {{{"light_source", "fluorescent"}, {"lux", 700}, {"measured_lux", 712}},
          {{"light_source", "led"}, {"lux", 300}}}},
        {"prompt", prompt}};
    if (arm) session["arm"] = {{"kind", "simulated"}, {"joints_deg", {0, 30, 0, 60, 0, 90, 0}}};
    const std::string path = (dir_ / "session.json").string();
    WriteJsonFile(path, session);
    return path;
  }

  fs::path dir_;
};

TEST_F(CaptureSessionTest, WritesADatasetTheReaderAccepts) {
  const CaptureSessionSpec spec = LoadCaptureSession(WriteSession(/*prompt=*/true, /*arm=*/true));
  // Prompts: per cloth background + cloth, then per condition Enter and the lux reading.
  std::istringstream in("\n\n\n\n\n705\n\n\n\n\n\n\n");
  std::ostringstream out;
  const std::string out_dir = (dir_ / "dataset").string();
  const CaptureSummary s = RunCaptureSession(spec, out_dir, in, out);
  EXPECT_EQ(s.model_images_written, 2);
  EXPECT_EQ(s.frames_written, 4);
  EXPECT_EQ(s.frames_total, 4);

  const std::vector<std::string> problems = CheckDataset(out_dir, /*decode_images=*/true);
  EXPECT_TRUE(problems.empty()) << problems.front();
  DatasetFrameSource source(out_dir);
  ASSERT_EQ(source.Keys().size(), 4u);
  const StereoFrame frame = source.LoadFrame(FrameKey{"No.1", {"led", 300}, 0});
  EXPECT_EQ(frame.left_rgb.size(), cv::Size(640, 480));
  EXPECT_EQ(frame.left_rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(21, 100, 50));  // the second left frame
  const FrameEntry& first = source.manifest().frames[0];
  EXPECT_EQ(first.measured_lux, 712.0);                                // Enter: the session's value
  EXPECT_EQ(source.manifest().frames[1].measured_lux, 705.0);          // typed at the prompt
  EXPECT_FALSE(source.manifest().frames[3].measured_lux.has_value());  // neither
  EXPECT_TRUE(first.meta["capture"].contains("skew_us"));
  EXPECT_EQ(first.meta["cameras"]["left"]["settings"]["requested"][0]["name"], "exposure");
  // As the simulated controller reports it: within the driver's arrival tolerance (1e-4 rad).
  EXPECT_NEAR(first.meta["hand"]["joints_deg"][1].get<double>(), 30.0, 0.006);
  EXPECT_TRUE(first.meta["hand"].contains("world_from_hand"));
  const ModelImagePair model = source.LoadModelImages("No.2", {"fluorescent", 700});
  EXPECT_EQ(model.cloth_rgb.at<cv::Vec3b>(0, 0)[0], 62);  // model frames 2 (background), 3 (cloth)
}

TEST_F(CaptureSessionTest, InterruptedSessionLeavesAValidPartialDatasetAndContinues) {
  const CaptureSessionSpec spec = LoadCaptureSession(WriteSession(/*prompt=*/false, /*arm=*/false));
  const std::string out_dir = (dir_ / "dataset").string();
  WriteFrames("left", 3);  // the left camera is "lost" after three pairs
  std::istringstream in;
  std::ostringstream out;
  EXPECT_THROW(RunCaptureSession(spec, out_dir, in, out), InputError);
  EXPECT_TRUE(CheckDataset(out_dir, true).empty());
  {
    DatasetFrameSource partial(out_dir);
    EXPECT_EQ(partial.Keys().size(), 3u);
  }
  WriteFrames("left", 4);
  const CaptureSummary s = RunCaptureSession(spec, out_dir, in, out);
  EXPECT_EQ(s.frames_already_present, 3);
  EXPECT_EQ(s.frames_written, 1);
  EXPECT_EQ(s.model_images_written, 0);
  EXPECT_TRUE(CheckDataset(out_dir, true).empty());
  EXPECT_EQ(DatasetFrameSource(out_dir).Keys().size(), 4u);
}

TEST_F(CaptureSessionTest, BadSessionFilesNameTheField) {
  const std::string path = WriteSession(false, false);
  Json json = ReadJsonFile(path);
  json["conditions"][0]["lux"] = -5;
  WriteJsonFile(path, json);
  try {
    LoadCaptureSession(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("conditions[0].lux"), std::string::npos) << e.what();
  }
  json = ReadJsonFile(path);
  json["conditions"][0]["lux"] = 5;
  json["camras"] = 1;
  WriteJsonFile(path, json);
  EXPECT_THROW(LoadCaptureSession(path), InputError);
}

}  // namespace
}  // namespace photomodel
