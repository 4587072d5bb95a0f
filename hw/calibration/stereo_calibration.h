// Stereo calibration from chessboard pairs: each camera alone (cv::calibrateCamera), then both
// together (cv::stereoCalibrate, intrinsics refined), giving a rig whose hand frame is the left
// camera (as `rig-import`: left camera_from_hand = I, right = [R | T], T in mm).
#pragma once

#include <string>
#include <vector>

#include "engine/stereo_rig.h"
#include "hw/calibration/chessboard.h"
#include "hw/calibration/image_list.h"

namespace photomodel {

struct StereoCalibrationOptions {
  ChessboardPattern pattern;
  int min_pairs = 4;             // pairs with the board found in both images, at least
  double warn_rms_px = 1.0;      // RMS reprojection error above which the result is called poor
  bool fix_k3 = true;            // k3 = 0: well-conditioned for few views (OpenCV's advice)
  bool zero_tangential = false;  // p1 = p2 = 0
  // OpenCV's distortion model by its coefficient count: 5 plumb-bob (default), 8 rational,
  // 12 + thin prism, 14 + tilted sensor. More coefficients need more, better spread views.
  int distortion_coefficients = 5;
  void Validate(const std::string& where) const;
};

struct PairDetection {
  StereoImagePaths paths;
  bool used = false;   // board found in both images
  std::string reason;  // why not, if not used
};

struct StereoCalibrationResult {
  StereoRig rig;
  double left_rms_px = 0;  // cv::calibrateCamera, each camera alone
  double right_rms_px = 0;
  double stereo_rms_px = 0;  // cv::stereoCalibrate, both cameras together
  double baseline_mm = 0;    // |T|
  int pairs_used = 0;
  std::vector<PairDetection> pairs;
  bool Poor(double warn_rms_px) const { return stereo_rms_px > warn_rms_px; }
};

// Reads the images (any format OpenImageIO reads; converted to grey), detects the board and
// calibrates. Throws InputError for unreadable images, mismatched image sizes or too few pairs.
StereoCalibrationResult CalibrateStereo(const std::vector<StereoImagePaths>& pairs,
                                        const StereoCalibrationOptions& options);

}  // namespace photomodel
