// A stereo frame made ready for many fitness calls: undistorted once, converted to hue (and tone) once.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <string>

#include "engine/hue.h"
#include "engine/stereo_rig.h"

namespace photomodel {

struct PreparedFrame {
  std::array<cv::Mat, 2> hue;               // CV_16S tenths of a degree, undistorted; [0] left
  std::array<cv::Mat, 2> tone;              // CV_8UC2 value and chroma (ComputeToneImage), undistorted
  std::array<PinholeCamera, 2> camera;      // the rig's cameras without distortion
  std::array<RigidTransform, 2> camera_from_hand;
};

// Checks sizes and types (naming `where`), undistorts with the rig's intrinsics and computes hue.
// Images are CV_8UC3 RGB.
PreparedFrame PrepareFrame(const StereoRig& rig, const cv::Mat& left_rgb, const cv::Mat& right_rgb,
                           const HueOptions& hue_options, const std::string& where = "stereo frame");

}  // namespace photomodel
