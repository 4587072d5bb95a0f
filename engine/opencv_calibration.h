// Import of OpenCV stereo calibration files (YAML or XML) as OpenCV's stereo_calib sample writes
// them: intrinsics (M1, D1, M2, D2) and extrinsics (R, T), possibly in one file or two.
// OpenCV's R, T map left-camera coordinates to right-camera coordinates (x_r = R x_l + T); we put
// the hand frame at the left camera, so left.camera_from_hand = I and right.camera_from_hand = [R|T].
#pragma once

#include <string>
#include <vector>

#include "engine/stereo_rig.h"

namespace photomodel {

struct OpenCvImportOptions {
  int width = 640;                   // image size: OpenCV's files do not store it
  int height = 480;
  double translation_scale_mm = 1.0;  // T is in calibration-target units (e.g. squares): mm per unit
};

// `paths` holds one or more files; keys are looked up across all of them.
StereoRig ImportOpenCvStereoCalibration(const std::vector<std::string>& paths,
                                        const OpenCvImportOptions& options);

}  // namespace photomodel
