// Forward kinematics of the PA10: joint angles -> flange and hand poses in the world (robot base)
// frame, and with the rig's camera_from_hand the cameras' poses in the world frame.
#pragma once

#include "engine/stereo_rig.h"
#include "hw/pa10/pa10_config.h"

namespace photomodel {

// The flange frame in the base frame: product of the seven DH link transforms.
RigidTransform WorldFromFlange(const Pa10Config& config, const JointVector& angles_rad);
// world_from_flange * flange_from_hand.
RigidTransform WorldFromHand(const Pa10Config& config, const JointVector& angles_rad);
// world_from_hand * hand_from_camera (= camera_from_hand^-1).
RigidTransform WorldFromCamera(const RigidTransform& world_from_hand, const RigCamera& camera);
// One DH link transform T_i = Rz(theta + offset) Tz(d) Tx(a) Rx(alpha).
RigidTransform DhTransform(const DhLink& link, double theta_rad);

}  // namespace photomodel
