#include "hw/camera/stereo_capture.h"

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "engine/error.h"

namespace photomodel {
namespace {

int64_t SteadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double BackendMs(cv::VideoCapture* capture) {
  try {
    return capture->get(cv::CAP_PROP_POS_MSEC);
  } catch (const cv::Exception&) {
    return 0;
  }
}

}  // namespace

cv::Mat ToRgb8(const cv::Mat& frame) {
  cv::Mat eight = frame;
  if (frame.depth() == CV_16U) frame.convertTo(eight, CV_8U, 1.0 / 257.0);
  cv::Mat rgb;
  switch (eight.channels()) {
    case 1:
      cv::cvtColor(eight, rgb, cv::COLOR_GRAY2RGB);
      break;
    case 3:
      cv::cvtColor(eight, rgb, cv::COLOR_BGR2RGB);
      break;
    case 4:
      cv::cvtColor(eight, rgb, cv::COLOR_BGRA2RGB);
      break;
    default:
      CV_Error(cv::Error::StsBadArg, "unsupported channel count");
  }
  return rgb;
}

Json StereoGrabMetaToJson(const StereoGrab& g) {
  return {{"pair_index", g.index},
          {"left_grab_us", g.left_grab_us},
          {"right_grab_us", g.right_grab_us},
          {"skew_us", g.skew_us},
          {"left_backend_ms", g.left_backend_ms},
          {"right_backend_ms", g.right_backend_ms}};
}

StereoCapture::StereoCapture(const StereoCaptureOptions& options) : options_(options) {
  opened_at_ns_ = SteadyNs();
  OpenVideoCapture(options_.left, "left camera", &left_);
  OpenVideoCapture(options_.right, "right camera", &right_);
  left_applied_ = ApplyCameraSettings(options_.left_settings, &left_);
  right_applied_ = ApplyCameraSettings(options_.right_settings, &right_);
  for (int i = 0; i < options_.warmup_frames; ++i) {
    Grab();
  }
  next_index_ = 0;
}

int64_t StereoCapture::NowUs() const { return (SteadyNs() - opened_at_ns_) / 1000; }

StereoGrab StereoCapture::Grab() {
  StereoGrab g;
  g.index = next_index_;
  const bool left_ok = left_.grab();
  g.left_grab_us = NowUs();
  const bool right_ok = right_.grab();
  g.right_grab_us = NowUs();
  g.skew_us = g.right_grab_us >= g.left_grab_us ? g.right_grab_us - g.left_grab_us
                                                : g.left_grab_us - g.right_grab_us;
  if (!left_ok || !right_ok) {
    throw InputError(std::string(!left_ok ? "left" : "right") + " camera (" +
                         (!left_ok ? options_.left : options_.right).ToString() + ")",
                     "grab failed at pair " + std::to_string(g.index) +
                         " (end of the file or sequence, or the camera was lost)");
  }
  cv::Mat left_raw, right_raw;
  if (!left_.retrieve(left_raw) || left_raw.empty()) {
    throw InputError("left camera (" + options_.left.ToString() + ")",
                     "retrieve failed at pair " + std::to_string(g.index));
  }
  if (!right_.retrieve(right_raw) || right_raw.empty()) {
    throw InputError("right camera (" + options_.right.ToString() + ")",
                     "retrieve failed at pair " + std::to_string(g.index));
  }
  g.left_backend_ms = BackendMs(&left_);
  g.right_backend_ms = BackendMs(&right_);
  g.left_rgb = ToRgb8(left_raw);
  g.right_rgb = ToRgb8(right_raw);
  ++next_index_;
  return g;
}

std::string StereoCapture::Describe() const {
  return "live stereo: left " + options_.left.ToString() + " (" + left_applied_.backend +
         "), right " + options_.right.ToString() + " (" + right_applied_.backend + ")";
}

Json StereoCapture::SettingsJson() const {
  return {
      {"left",
       {{"source", options_.left.ToString()}, {"settings", AppliedSettingsToJson(left_applied_)}}},
      {"right",
       {{"source", options_.right.ToString()},
        {"settings", AppliedSettingsToJson(right_applied_)}}}};
}

}  // namespace photomodel
