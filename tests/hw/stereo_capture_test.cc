// Live sources through the real OpenCV videoio code paths: image sequences written to a temporary
// folder, and GStreamer's videotestsrc when OpenCV's GStreamer backend works here.
#include "hw/camera/stereo_capture.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "datasets/image_io.h"
#include "engine/error.h"
#include "engine/synthetic_scene.h"
#include "hw/camera/live_frame_source.h"

namespace photomodel {
namespace {

namespace fs = std::filesystem;

class ImageSequenceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("photomodel_hw_seq_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Pair i: left is uniformly (10 i, 0, 200) in RGB, right (0, 10 i, 100), 640x480.
    for (int i = 0; i < kFrames; ++i) {
      char name[64];
      std::snprintf(name, sizeof(name), "left_%02d.png", i);
      WriteImage((dir_ / name).string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(10 * i, 0, 200)));
      std::snprintf(name, sizeof(name), "right_%02d.png", i);
      WriteImage((dir_ / name).string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 10 * i, 100)));
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  StereoCaptureOptions Options() const {
    StereoCaptureOptions options;
    options.left = ParseVideoSourceSpec((dir_ / "left_%02d.png").string(), "left");
    options.right = ParseVideoSourceSpec("images:" + (dir_ / "right_%02d.png").string(), "right");
    return options;
  }

  static constexpr int kFrames = 4;
  fs::path dir_;
};

TEST(VideoSourceSpecTest, ParsesEveryKind) {
  EXPECT_EQ(ParseVideoSourceSpec("0", "x").kind, VideoSourceKind::kV4l2Device);
  EXPECT_EQ(ParseVideoSourceSpec("/dev/video2", "x").device_index, 2);
  EXPECT_EQ(ParseVideoSourceSpec("v4l2:1", "x").device_index, 1);
  EXPECT_EQ(ParseVideoSourceSpec("videotestsrc ! appsink", "x").kind, VideoSourceKind::kGStreamer);
  EXPECT_EQ(ParseVideoSourceSpec("gst:videotestsrc", "x").target, "videotestsrc");
  EXPECT_EQ(ParseVideoSourceSpec("dir/left_%02d.png", "x").kind, VideoSourceKind::kImageSequence);
  EXPECT_EQ(ParseVideoSourceSpec("run.avi", "x").kind, VideoSourceKind::kVideoFile);
  EXPECT_EQ(ParseVideoSourceSpec("file:a%d.avi", "x").kind, VideoSourceKind::kVideoFile);
  const auto spec = ParseVideoSourceSpec("images:a_%03d.png", "x");
  EXPECT_EQ(ParseVideoSourceSpec(spec.ToString(), "x").target, spec.target);
  EXPECT_THROW(ParseVideoSourceSpec("", "x"), InputError);
  EXPECT_THROW(ParseVideoSourceSpec("webcam:0", "x"), InputError);
  EXPECT_THROW(ParseVideoSourceSpec("v4l2:front", "x"), InputError);
}

TEST(VideoSourceSpecTest, MissingSourcesAreInputErrors) {
  StereoCaptureOptions options;
  options.left = ParseVideoSourceSpec("/nonexistent/left_%02d.png", "left");
  options.right = options.left;
  EXPECT_THROW(StereoCapture{options}, InputError);
}

TEST_F(ImageSequenceTest, GrabsPairsInOrderWithTimestampsUntilTheEnd) {
  StereoCapture capture(Options());
  int64_t last_us = -1;
  for (int i = 0; i < kFrames; ++i) {
    const StereoGrab g = capture.Grab();
    EXPECT_EQ(g.index, i);
    ASSERT_EQ(g.left_rgb.type(), CV_8UC3);
    ASSERT_EQ(g.left_rgb.size(), cv::Size(640, 480));
    // RGB order preserved through the BGR backend.
    const cv::Vec3b l = g.left_rgb.at<cv::Vec3b>(100, 100);
    const cv::Vec3b r = g.right_rgb.at<cv::Vec3b>(100, 100);
    EXPECT_EQ(l, cv::Vec3b(10 * i, 0, 200)) << "pair " << i;
    EXPECT_EQ(r, cv::Vec3b(0, 10 * i, 100)) << "pair " << i;
    EXPECT_GE(g.left_grab_us, last_us);
    EXPECT_GE(g.right_grab_us, g.left_grab_us);
    EXPECT_EQ(g.skew_us, g.right_grab_us - g.left_grab_us);
    last_us = g.right_grab_us;
  }
  EXPECT_THROW(capture.Grab(), InputError);  // end of the sequence
}

TEST_F(ImageSequenceTest, SettingsAreRecordedAsReadBack) {
  StereoCaptureOptions options = Options();
  options.left_settings.exposure = 50;
  options.left_settings.gain = 2;
  StereoCapture capture(options);
  const AppliedSettings& applied = capture.LeftApplied();
  ASSERT_EQ(applied.properties.size(), 2u);
  EXPECT_EQ(applied.properties[0].name, "exposure");
  EXPECT_EQ(applied.properties[0].requested, 50);
  // An image sequence has no exposure control: not accepted, and that is what gets recorded.
  EXPECT_FALSE(applied.properties[0].accepted);
  const Json json = capture.SettingsJson();
  EXPECT_EQ(json["left"]["settings"]["requested"][1]["name"], "gain");
  EXPECT_TRUE(json["right"]["settings"]["requested"].empty());
}

TEST_F(ImageSequenceTest, LiveFrameSourceGivesFramesWithCaptureMetadata) {
  const FrameKey key{"No.1", {"led", 700}, 0};
  LiveFrameSource source(std::make_unique<StereoCapture>(Options()), DefaultRig(),
                         DefaultModelCamera(), {key});
  ASSERT_EQ(source.Keys().size(), 1u);
  const StereoFrame first = source.LoadFrame(key);
  const StereoFrame second = source.LoadFrame(key);
  EXPECT_EQ(first.meta.key, key);
  EXPECT_EQ(first.meta.extra["capture"]["pair_index"], 0);
  EXPECT_EQ(second.meta.extra["capture"]["pair_index"], 1);
  EXPECT_TRUE(second.meta.extra["capture"].contains("skew_us"));
  EXPECT_TRUE(first.meta.extra["cameras"]["left"].contains("settings"));
  EXPECT_EQ(second.left_rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 0, 200));
  EXPECT_THROW(source.LoadFrame(FrameKey{"No.2", {"led", 700}, 0}), InputError);
  EXPECT_THROW(source.LoadModelImages("No.1", {"led", 700}), InputError);
  source.SetModelImages("No.1", {"led", 700}, {first.left_rgb, first.right_rgb});
  EXPECT_EQ(source.LoadModelImages("No.1", {"led", 700}).cloth_rgb.size(), cv::Size(640, 480));
}

TEST_F(ImageSequenceTest, FrameSizeMustMatchTheRig) {
  StereoRig rig = DefaultRig();
  rig.left.camera.width = 320;
  LiveFrameSource source(std::make_unique<StereoCapture>(Options()), rig, DefaultModelCamera());
  EXPECT_THROW(source.LoadFrame(source.Keys()[0]), InputError);
}

TEST(GStreamerTest, VideoTestSrcPairs) {
  const std::string pipeline = "videotestsrc num-buffers=5 ! videoconvert ! appsink";
  cv::VideoCapture probe;
  bool opened = false;
  try {
    opened = probe.open(pipeline, cv::CAP_GSTREAMER);
  } catch (const cv::Exception&) {
  }
  if (!opened) {
    GTEST_SKIP() << "OpenCV's GStreamer backend cannot open \"" << pipeline
                 << "\" here (OpenCV without GStreamer, or gstreamer1.0-plugins-base missing)";
  }
  probe.release();
  StereoCaptureOptions options;
  options.left = ParseVideoSourceSpec("gst:" + pipeline, "left");
  options.right = ParseVideoSourceSpec(pipeline, "right");
  StereoCapture capture(options);
  EXPECT_EQ(capture.LeftApplied().backend, "GSTREAMER");
  for (int i = 0; i < 5; ++i) {
    const StereoGrab g = capture.Grab();
    EXPECT_EQ(g.left_rgb.type(), CV_8UC3);
    EXPECT_FALSE(g.left_rgb.empty());
    EXPECT_EQ(g.left_rgb.size(), g.right_rgb.size());
    EXPECT_GE(g.skew_us, 0);
    // Both run the same deterministic test pattern: identical frames.
    EXPECT_EQ(cv::norm(g.left_rgb, g.right_rgb, cv::NORM_INF), 0.0) << "pair " << i;
  }
  EXPECT_THROW(capture.Grab(), InputError);  // num-buffers=5: end of stream
}

}  // namespace
}  // namespace photomodel
