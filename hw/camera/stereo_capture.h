// Two live cameras grabbed as a pair: grab() both (latching the frames as close together as the
// backends allow), then retrieve() both (the slow decode), so the skew between the two exposures
// is only the time between the two grab() calls. Every pair carries its timestamps and skew.
#pragma once

#include <cstdint>
#include <opencv2/videoio.hpp>
#include <string>

#include "engine/json_reader.h"
#include "hw/camera/camera_settings.h"
#include "hw/camera/video_source_spec.h"

namespace photomodel {

struct StereoCaptureOptions {
  VideoSourceSpec left, right;
  CameraSettings left_settings, right_settings;
  int warmup_frames = 0;  // pairs grabbed and dropped after opening (auto modes settle)
};

struct StereoGrab {
  cv::Mat left_rgb, right_rgb;  // CV_8UC3, RGB order
  int64_t index = 0;            // pair number since opening (0-based, after warm-up)
  // Host steady-clock time (microseconds since the capture was opened) when each grab() returned.
  int64_t left_grab_us = 0, right_grab_us = 0;
  // |right_grab_us - left_grab_us|: an upper bound on the skew between the two frames' latching.
  int64_t skew_us = 0;
  // The backends' own timestamps (CAP_PROP_POS_MSEC), when they give one (0 otherwise).
  double left_backend_ms = 0, right_backend_ms = 0;
};

Json StereoGrabMetaToJson(const StereoGrab& grab);

class StereoCapture {
 public:
  // Opens both sources and applies the settings; throws InputError if either cannot be opened.
  explicit StereoCapture(const StereoCaptureOptions& options);

  // Grabs and retrieves one pair; throws InputError naming the camera if a grab or retrieve fails
  // (end of a file or sequence, or a lost camera).
  StereoGrab Grab();

  const AppliedSettings& LeftApplied() const { return left_applied_; }
  const AppliedSettings& RightApplied() const { return right_applied_; }
  const StereoCaptureOptions& Options() const { return options_; }
  std::string Describe() const;
  // Settings as applied and read back, for the FrameMeta's `extra`.
  Json SettingsJson() const;

 private:
  int64_t NowUs() const;
  StereoCaptureOptions options_;
  cv::VideoCapture left_, right_;
  AppliedSettings left_applied_, right_applied_;
  int64_t opened_at_ns_ = 0;
  int64_t next_index_ = 0;
};

// Converts a retrieved frame (BGR, BGRA or grey; 8 or 16 bit) to 8-bit RGB.
cv::Mat ToRgb8(const cv::Mat& frame);

}  // namespace photomodel
