#include "hw/pa10/pa10_kinematics.h"

namespace photomodel {

RigidTransform DhTransform(const DhLink& link, double theta_rad) {
  RigidTransform t = RigidTransform::Identity();
  t.rotate(
      Eigen::AngleAxisd(theta_rad + DegToRad(link.theta_offset_deg), Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(link.a_mm, 0, link.d_mm));
  t.rotate(Eigen::AngleAxisd(DegToRad(link.alpha_deg), Eigen::Vector3d::UnitX()));
  return t;
}

RigidTransform WorldFromFlange(const Pa10Config& config, const JointVector& q) {
  RigidTransform t = RigidTransform::Identity();
  for (int j = 0; j < kPa10Joints; ++j) t = t * DhTransform(config.dh[j], q[j]);
  return t;
}

RigidTransform WorldFromHand(const Pa10Config& config, const JointVector& q) {
  return WorldFromFlange(config, q) * config.flange_from_hand;
}

RigidTransform WorldFromCamera(const RigidTransform& world_from_hand, const RigCamera& camera) {
  return world_from_hand * camera.camera_from_hand.inverse();
}

}  // namespace photomodel
