// A pinhole camera with OpenCV's lens distortion model and its image size. `distortion` holds 0, 4,
// 5, 8, 12 or 14 coefficients in OpenCV's order: k1, k2, p1, p2[, k3[, k4, k5, k6[, s1, s2, s3,
// s4[, tau_x, tau_y]]]] (plumb-bob, rational, thin-prism and tilted-sensor models).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <vector>
#include <string>

#include "engine/json_reader.h"

namespace photomodel {

struct PinholeCamera {
  int width = 640;
  int height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::vector<double> distortion;  // OpenCV order; empty = none

  bool HasDistortion() const;
  // Projects a point in the camera frame (mm, z forward) to pixel coordinates, distortion included.
  // Returns false if the point is not in front of the camera.
  bool Project(const Eigen::Vector3d& point_in_camera, Eigen::Vector2d* pixel) const;
  // The same without distortion: the model of an undistorted frame.
  bool ProjectPinhole(const Eigen::Vector3d& point_in_camera, Eigen::Vector2d* pixel) const;
  // The ray direction (z = 1) through a pixel of the undistorted image.
  Eigen::Vector3d UnprojectPinhole(const Eigen::Vector2d& pixel) const;
  // Normalized coordinates (z = 1) of a pixel of the distorted (raw) image, by Newton inversion.
  Eigen::Vector3d UnprojectDistorted(const Eigen::Vector2d& pixel) const;
  // Normalized pinhole coordinates (z = 1) -> distorted normalized coordinates (OpenCV's model).
  Eigen::Vector2d Distort(const Eigen::Vector2d& normalized) const;

  cv::Mat CameraMatrix() const;      // 3x3 CV_64F
  cv::Mat DistortionCoeffs() const;  // 1xN CV_64F, N = distortion.size() (1x4 zeros when empty)
  PinholeCamera WithoutDistortion() const;

  // Throws InputError naming `where` if a value is invalid (non-positive size or focal length, ...).
  void Validate(const std::string& where) const;
};

// The OpenCV distortion model with `count` coefficients ("plumb-bob", "rational", ...); throws
// InputError naming `where` for a count OpenCV does not define (only 0, 4, 5, 8, 12, 14).
std::string DistortionModelName(size_t count, const std::string& where);

Json CameraToJson(const PinholeCamera& camera);
PinholeCamera CameraFromJson(const JsonReader& reader);

}  // namespace photomodel
