// Inverse kinematics of the PA10: the joint angles, within the limits, that put the hand at a
// pose in the world frame. The arm is redundant (7 joints for 6 degrees of freedom), so the
// answer depends on where the search starts: damped least squares steps from `seed` (usually
// the arm's current angles) give a solution near it, and so a short joint-space move.
#pragma once

#include <optional>
#include <string>

#include "hw/pa10/pa10_config.h"

namespace photomodel {

struct InverseKinematicsOptions {
  double position_tolerance_mm = 0.01;
  double rotation_tolerance_rad = 1e-5;
  int max_iterations = 300;
  double damping = 0.05;          // lambda of the damped least squares step
  double max_step_rad = 0.2;      // per iteration and joint
  double length_scale_mm = 1000;  // 1 m of position error weighs as 1 rad of rotation
};

// nullopt (with `why`) when no angles within the limits reach the pose from `seed`.
std::optional<JointVector> SolveHandPose(const Pa10Config& config,
                                         const RigidTransform& world_from_hand,
                                         const JointVector& seed, std::string* why,
                                         const InverseKinematicsOptions& options = {});

}  // namespace photomodel
