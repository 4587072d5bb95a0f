// A pinhole camera with OpenCV's distortion model (k1, k2, p1, p2, k3) and its image size.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <string>

#include "engine/json_reader.h"

namespace photomodel {

struct PinholeCamera {
  int width = 640;
  int height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  // k1, k2, p1, p2, k3 (OpenCV order)

  bool HasDistortion() const;
  // Projects a point in the camera frame (mm, z forward) to pixel coordinates, distortion included.
  // Returns false if the point is not in front of the camera.
  bool Project(const Eigen::Vector3d& point_in_camera, Eigen::Vector2d* pixel) const;
  // The same without distortion: the model of an undistorted frame.
  bool ProjectPinhole(const Eigen::Vector3d& point_in_camera, Eigen::Vector2d* pixel) const;
  // The ray direction (z = 1) through a pixel of the undistorted image.
  Eigen::Vector3d UnprojectPinhole(const Eigen::Vector2d& pixel) const;
  // Normalized coordinates (z = 1) of a pixel of the distorted (raw) image, by iterative inversion.
  Eigen::Vector3d UnprojectDistorted(const Eigen::Vector2d& pixel) const;

  cv::Mat CameraMatrix() const;      // 3x3 CV_64F
  cv::Mat DistortionCoeffs() const;  // 1x5 CV_64F
  PinholeCamera WithoutDistortion() const;

  // Throws InputError naming `where` if a value is invalid (non-positive size or focal length, ...).
  void Validate(const std::string& where) const;
};

Json CameraToJson(const PinholeCamera& camera);
PinholeCamera CameraFromJson(const JsonReader& reader);

}  // namespace photomodel
