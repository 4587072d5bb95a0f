// The Mitsubishi PA10-7C's kinematic description: Denavit-Hartenberg parameters (standard/distal
// convention: T_i = Rz(theta_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i)), joint and speed limits,
// and the hand (stereo rig) frame relative to the flange. Configurable as JSON because published
// parameter sets differ (see hw/README.md for the source of the defaults and what to verify).
#pragma once

#include <array>
#include <string>

#include "engine/json_reader.h"
#include "engine/pose.h"

namespace photomodel {

constexpr int kPa10Joints = 7;
using JointVector = std::array<double, kPa10Joints>;  // radians (or rad/s) per axis S1..W2

struct DhLink {
  double a_mm = 0;
  double alpha_deg = 0;
  double d_mm = 0;
  double theta_offset_deg = 0;
};

struct JointLimit {
  double min_deg = -180;
  double max_deg = 180;
  double max_speed_deg_s = 57;
  double max_accel_deg_s2 = 228;  // the trajectory's ramps (our choice: full speed in 0.25 s)
};

struct Pa10Config {
  std::array<DhLink, kPa10Joints> dh;
  std::array<JointLimit, kPa10Joints> limits;
  // Maps hand-frame points into the flange frame (the mount of the stereo rig on the flange).
  RigidTransform flange_from_hand = RigidTransform::Identity();

  // The PA10-7C defaults (hw/README.md: link lengths 317/450/480/70 mm; limits to be verified).
  static Pa10Config Default7C();
  // Throws InputError naming `where` (min < max, speeds > 0, finite values, orthonormal rotation).
  void Validate(const std::string& where) const;
  // True if every angle lies within its joint's limits.
  bool WithinLimits(const JointVector& angles_rad) const;
  double MinRad(int joint) const;
  double MaxRad(int joint) const;
  double MaxSpeedRadS(int joint) const;
  double MaxAccelRadS2(int joint) const;
};

// {"format": "photomodel.pa10", "version": 1, "dh": [7 x {"a_mm", "alpha_deg", "d_mm",
//  "theta_offset_deg"}], "joint_limits": [7 x {"min_deg", "max_deg", "max_speed_deg_s",
//  "max_accel_deg_s2" (optional: 4 x max_speed_deg_s)}],
//  "flange_from_hand": TRANSFORM}; "dh", "joint_limits", "flange_from_hand" default to Default7C().
Json Pa10ConfigToJson(const Pa10Config& config);
Pa10Config Pa10ConfigFromJson(const Json& json, const std::string& source);
Pa10Config LoadPa10Config(const std::string& path);

double DegToRad(double deg);
double RadToDeg(double rad);

}  // namespace photomodel
