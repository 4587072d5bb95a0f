#include "hw/calibration/stereo_calibration.h"

#include <opencv2/calib3d.hpp>

#include "engine/error.h"

namespace photomodel {
namespace {

PinholeCamera CameraFrom(const cv::Mat& k, const cv::Mat& d, cv::Size size, int coefficients) {
  PinholeCamera camera;
  camera.width = size.width;
  camera.height = size.height;
  camera.fx = k.at<double>(0, 0);
  camera.fy = k.at<double>(1, 1);
  camera.cx = k.at<double>(0, 2);
  camera.cy = k.at<double>(1, 2);
  // stereoCalibrate may hand back all 14 of OpenCV's coefficients for the rational model; those
  // beyond the fitted model were held at zero, so the model's own count is kept.
  camera.distortion.assign(d.begin<double>(), d.end<double>());
  for (size_t i = static_cast<size_t>(coefficients); i < camera.distortion.size(); ++i)
    CV_Assert(camera.distortion[i] == 0.0);
  camera.distortion.resize(static_cast<size_t>(coefficients), 0.0);
  return camera;
}

}  // namespace

void StereoCalibrationOptions::Validate(const std::string& where) const {
  pattern.Validate(where);
  if (min_pairs < 1) throw InputError(where, "min_pairs: expected at least 1");
  if (!(warn_rms_px > 0)) throw InputError(where, "warn_rms_px: expected a positive value");
  const int n = distortion_coefficients;
  if (n != 5 && n != 8 && n != 12 && n != 14)
    throw InputError(where, "distortion model of " + std::to_string(n) +
                                " coefficients: expected 5, 8, 12 or 14");
}

StereoCalibrationResult CalibrateStereo(const std::vector<StereoImagePaths>& pairs,
                                        const StereoCalibrationOptions& options) {
  options.Validate("calibration options");
  StereoCalibrationResult result;
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> left_points, right_points;
  cv::Size size;
  const std::vector<cv::Point3f> board = options.pattern.ObjectPoints();
  for (const StereoImagePaths& paths : pairs) {
    PairDetection detection{paths, false, ""};
    const cv::Mat left = ReadGreyImage(paths.left);
    const cv::Mat right = ReadGreyImage(paths.right);
    if (left.size() != right.size()) {
      throw InputError(paths.right, "image size " + std::to_string(right.cols) + "x" +
                                        std::to_string(right.rows) + " differs from " + paths.left);
    }
    if (size.empty()) size = left.size();
    if (left.size() != size) {
      throw InputError(paths.left, "image size differs from the first pair's " +
                                       std::to_string(size.width) + "x" +
                                       std::to_string(size.height));
    }
    const auto left_corners = FindChessboard(left, options.pattern);
    const auto right_corners = FindChessboard(right, options.pattern);
    if (!left_corners || !right_corners) {
      detection.reason = std::string("board not found in the ") + (!left_corners && !right_corners
                                                                       ? "left and right images"
                                                                   : !left_corners ? "left image"
                                                                                   : "right image");
    } else {
      detection.used = true;
      object_points.push_back(board);
      left_points.push_back(*left_corners);
      right_points.push_back(*right_corners);
    }
    result.pairs.push_back(detection);
  }
  result.pairs_used = static_cast<int>(object_points.size());
  if (result.pairs_used < options.min_pairs) {
    throw InputError("calibration images",
                     "the " + std::to_string(options.pattern.columns) + "x" +
                         std::to_string(options.pattern.rows) +
                         " board was found in both images of " + std::to_string(result.pairs_used) +
                         " of " + std::to_string(pairs.size()) + " pairs, expected at least " +
                         std::to_string(options.min_pairs) +
                         " (is --pattern the number of inner corners?)");
  }
  int flags = 0;
  if (options.fix_k3) flags |= cv::CALIB_FIX_K3;
  if (options.zero_tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (options.distortion_coefficients >= 8) flags |= cv::CALIB_RATIONAL_MODEL;
  if (options.distortion_coefficients >= 12) flags |= cv::CALIB_THIN_PRISM_MODEL;
  if (options.distortion_coefficients >= 14) flags |= cv::CALIB_TILTED_MODEL;
  cv::Mat k_left, d_left, k_right, d_right;
  std::vector<cv::Mat> rvecs, tvecs;
  result.left_rms_px =
      cv::calibrateCamera(object_points, left_points, size, k_left, d_left, rvecs, tvecs, flags);
  result.right_rms_px =
      cv::calibrateCamera(object_points, right_points, size, k_right, d_right, rvecs, tvecs, flags);
  cv::Mat r, t, e, f;
  result.stereo_rms_px = cv::stereoCalibrate(
      object_points, left_points, right_points, k_left, d_left, k_right, d_right, size, r, t, e, f,
      flags | cv::CALIB_USE_INTRINSIC_GUESS,
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-6));

  result.rig.left.camera = CameraFrom(k_left, d_left, size, options.distortion_coefficients);
  result.rig.right.camera = CameraFrom(k_right, d_right, size, options.distortion_coefficients);
  result.rig.left.camera_from_hand = RigidTransform::Identity();
  RigidTransform right_from_left = RigidTransform::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) right_from_left.linear()(i, j) = r.at<double>(i, j);
    right_from_left.translation()(i) = t.at<double>(i);
  }
  result.rig.right.camera_from_hand = right_from_left;
  result.baseline_mm = right_from_left.translation().norm();
  result.rig.Validate("calibration result");
  return result;
}

}  // namespace photomodel
