// Hand-eye calibration of the cameras on the PA10's flange: a chessboard fixed in the world, seen
// by one camera of the rig from several arm poses; cv::calibrateHandEye solves AX = XB for the
// camera's pose on the flange, and the rig's camera_from_hand turns it into flange_from_hand (the
// PA10 JSON's field), so forward kinematics gives the cameras' poses in the world.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "engine/stereo_rig.h"
#include "hw/calibration/chessboard.h"
#include "hw/pa10/pa10_config.h"

namespace photomodel {

struct HandEyeOptions {
  ChessboardPattern pattern;
  int camera_side = 0;          // which rig camera saw the board: 0 left, 1 right
  std::string method = "tsai";  // tsai, park, horaud, andreff, daniilidis (OpenCV's methods)
  int min_views = 3;            // at least two motions with different rotation axes
  double warn_spread_mm = 2.0;  // board position scatter above which the result is called poor
  bool refine = true;           // then minimise the corners' reprojection error (refinement.h)
  void Validate(const std::string& where) const;
};

// One arm pose: where the flange was (forward kinematics of the recorded joint angles, or the
// controller's own pose) and the board's inner corners detected in the camera's image.
struct HandEyeObservation {
  std::string label;  // image file or view index, for messages
  RigidTransform world_from_flange;
  std::vector<cv::Point2f> corners;
};

struct HandEyeResult {
  RigidTransform flange_from_camera;
  RigidTransform flange_from_hand;  // flange_from_camera * camera_from_hand
  RigidTransform world_from_board;  // the board in the world (refined with the transform)
  // The board is fixed, so every view should put it at the same world pose: the RMS scatter of
  // the views' board positions (mm) and orientations (deg) about world_from_board measures the fit.
  double board_spread_mm = 0;
  double board_spread_deg = 0;
  // Corners predicted through world_from_board, the flange poses and the estimate vs detected,
  // after refinement and of the closed form alone.
  double reprojection_rms_px = 0;
  double closed_form_reprojection_rms_px = 0;
  int views_used = 0;
  bool Poor(double warn_spread_mm) const { return board_spread_mm > warn_spread_mm; }
};

// Throws InputError with fewer than `min_views` views or an unknown method.
HandEyeResult SolveHandEye(const std::vector<HandEyeObservation>& views, const StereoRig& rig,
                           const HandEyeOptions& options);

// A views file (hw/README.md, "Hand-eye calibration"): images and the arm pose of each.
struct HandEyeViewFile {
  std::string image;  // resolved against the views file's folder
  RigidTransform world_from_flange;
};
// "joints_deg" go through forward kinematics with `pa10`; "world_from_flange" is taken as is.
std::vector<HandEyeViewFile> LoadHandEyeViews(const std::string& path, const Pa10Config& pa10);

struct HandEyeImageResult {
  HandEyeResult result;
  std::vector<std::string> skipped;  // images where the board was not found
};
// Detects the board in each image (which must have the rig camera's size) and solves.
HandEyeImageResult CalibrateHandEyeFromImages(const std::vector<HandEyeViewFile>& views,
                                              const StereoRig& rig, const HandEyeOptions& options);

}  // namespace photomodel
