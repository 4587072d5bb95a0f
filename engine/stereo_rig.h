// The stereo pair on the robot hand: two cameras and their camera_from_hand transforms.
// The JSON format is documented in docs/formats.md ("Rig JSON").
#pragma once

#include <string>

#include "engine/camera.h"
#include "engine/pose.h"

namespace photomodel {

struct RigCamera {
  PinholeCamera camera;
  RigidTransform camera_from_hand = RigidTransform::Identity();
};

struct StereoRig {
  RigCamera left;
  RigCamera right;

  const RigCamera& operator[](int side) const { return side == 0 ? left : right; }
  // Throws InputError naming `where` on invalid cameras or non-orthonormal rotations.
  void Validate(const std::string& where) const;
};

// Checks that `rotation` is orthonormal with determinant +1 within 1e-6.
void ValidateRotation(const Eigen::Matrix3d& rotation, const std::string& where);

Json RigToJson(const StereoRig& rig);
StereoRig RigFromJson(const Json& json, const std::string& source);
StereoRig LoadRig(const std::string& path);
void SaveRig(const StereoRig& rig, const std::string& path);

Json TransformToJson(const RigidTransform& transform);
RigidTransform TransformFromJson(const JsonReader& reader);

}  // namespace photomodel
