#include "hw/pa10/pa10_inverse_kinematics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hw/pa10/pa10_kinematics.h"

namespace photomodel {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Jacobian = Eigen::Matrix<double, 6, kPa10Joints>;

// Position error (scaled to "radians") and rotation error (axis x angle) from `at` to `target`.
Vector6 PoseError(const RigidTransform& target, const RigidTransform& at, double length_scale) {
  Vector6 e;
  e.head<3>() = (target.translation() - at.translation()) / length_scale;
  const Eigen::AngleAxisd rotation(target.linear() * at.linear().transpose());
  e.tail<3>() = rotation.angle() * rotation.axis();
  return e;
}

void Clamp(const Pa10Config& config, JointVector* q) {
  for (int j = 0; j < kPa10Joints; ++j)
    (*q)[j] = std::clamp((*q)[j], config.MinRad(j), config.MaxRad(j));
}

}  // namespace

std::optional<JointVector> SolveHandPose(const Pa10Config& config,
                                         const RigidTransform& world_from_hand,
                                         const JointVector& seed, std::string* why,
                                         const InverseKinematicsOptions& options) {
  const RigidTransform target = world_from_hand * config.flange_from_hand.inverse();
  JointVector q = seed;
  Clamp(config, &q);
  double position_mm = 0, rotation_rad = 0;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    const RigidTransform at = WorldFromFlange(config, q);
    const Vector6 e = PoseError(target, at, options.length_scale_mm);
    position_mm = e.head<3>().norm() * options.length_scale_mm;
    rotation_rad = e.tail<3>().norm();
    if (position_mm <= options.position_tolerance_mm &&
        rotation_rad <= options.rotation_tolerance_rad) {
      return q;
    }
    // Numerical Jacobian of the flange pose (central differences).
    Jacobian jacobian;
    constexpr double kStep = 1e-6;
    for (int j = 0; j < kPa10Joints; ++j) {
      JointVector plus = q, minus = q;
      plus[j] += kStep;
      minus[j] -= kStep;
      const RigidTransform tp = WorldFromFlange(config, plus), tm = WorldFromFlange(config, minus);
      jacobian.col(j) = (PoseError(tp, at, options.length_scale_mm) -
                         PoseError(tm, at, options.length_scale_mm)) /
                        (2 * kStep);
    }
    const Eigen::Matrix<double, 6, 6> damped =
        jacobian * jacobian.transpose() +
        options.damping * options.damping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, kPa10Joints, 1> step =
        jacobian.transpose() * damped.ldlt().solve(e);
    const double scale = std::min(1.0, options.max_step_rad / step.cwiseAbs().maxCoeff());
    for (int j = 0; j < kPa10Joints; ++j) q[j] += scale * step[j];
    Clamp(config, &q);
  }
  char text[200];
  std::snprintf(text, sizeof(text),
                "no joint angles within the limits reach the hand pose from the start angles "
                "(left %.2f mm and %.4f deg off after %d iterations)",
                position_mm, rotation_rad * 180 / M_PI, options.max_iterations);
  *why = text;
  return std::nullopt;
}

}  // namespace photomodel
