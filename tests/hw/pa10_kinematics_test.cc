// PA10 kinematics: the default DH set's geometry, JSON round trips and camera poses in the world.
#include "hw/pa10/pa10_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/error.h"
#include "engine/synthetic_scene.h"

namespace photomodel {
namespace {

JointVector Deg(std::array<double, kPa10Joints> deg) {
  JointVector q;
  for (int j = 0; j < kPa10Joints; ++j) q[j] = DegToRad(deg[j]);
  return q;
}

TEST(Pa10KinematicsTest, ZeroPoseIsStraightUp) {
  const Pa10Config c = Pa10Config::Default7C();
  const RigidTransform t = WorldFromFlange(c, {});
  EXPECT_NEAR((t.translation() - Eigen::Vector3d(0, 0, 317 + 450 + 480 + 70)).norm(), 0, 1e-9);
  EXPECT_NEAR((t.linear() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
}

TEST(Pa10KinematicsTest, ShoulderAndElbowPitchSwingTheLinks) {
  const Pa10Config c = Pa10Config::Default7C();
  // S2 at 90 deg: everything above the shoulder horizontal, at the shoulder's height.
  const Eigen::Vector3d p = WorldFromFlange(c, Deg({0, 90, 0, 0, 0, 0, 0})).translation();
  EXPECT_NEAR(p.z(), 317, 1e-9);
  EXPECT_NEAR(p.head<2>().norm(), 450 + 480 + 70, 1e-9);
  // E1 at 90 deg: upper arm up, forearm and wrist horizontal at the elbow's height.
  const Eigen::Vector3d e = WorldFromFlange(c, Deg({0, 0, 0, 90, 0, 0, 0})).translation();
  EXPECT_NEAR(e.z(), 317 + 450, 1e-9);
  EXPECT_NEAR(e.head<2>().norm(), 480 + 70, 1e-9);
  // Rolls (S3, E2, W2) about the straight arm do not move the flange.
  const Eigen::Vector3d r = WorldFromFlange(c, Deg({0, 0, 40, 0, -70, 0, 120})).translation();
  EXPECT_NEAR(r.z(), 1317, 1e-9);
}

TEST(Pa10KinematicsTest, BaseRotationRotatesTheFlangeAboutZ) {
  const Pa10Config c = Pa10Config::Default7C();
  JointVector q = Deg({0, 30, 10, 60, -20, 45, 15});
  const RigidTransform a = WorldFromFlange(c, q);
  q[0] += DegToRad(35);
  const RigidTransform b = WorldFromFlange(c, q);
  const Eigen::AngleAxisd rz(DegToRad(35), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR((rz * a.translation() - b.translation()).norm(), 0, 1e-9);
  EXPECT_NEAR((rz.toRotationMatrix() * a.linear() - b.linear()).norm(), 0, 1e-9);
  EXPECT_NEAR(std::abs(b.linear().determinant() - 1), 0, 1e-12);
}

TEST(Pa10KinematicsTest, CamerasInTheWorldFollowTheHandEyeTransforms) {
  Pa10Config c = Pa10Config::Default7C();
  c.flange_from_hand = RigidTransform::Identity();
  c.flange_from_hand.translation() = Eigen::Vector3d(0, 0, 100);
  const StereoRig rig = DefaultRig();
  const JointVector q = Deg({10, 30, 0, 60, 0, 90, 0});
  const RigidTransform world_from_hand = WorldFromHand(c, q);
  EXPECT_NEAR(
      (world_from_hand.translation() - WorldFromFlange(c, q) * Eigen::Vector3d(0, 0, 100)).norm(),
      0, 1e-9);
  for (int side = 0; side < 2; ++side) {
    const RigidTransform world_from_camera = WorldFromCamera(world_from_hand, rig[side]);
    // A point on the camera's optical axis maps back to (0, 0, z) in the camera frame.
    const Eigen::Vector3d point_in_world = world_from_camera * Eigen::Vector3d(0, 0, 685);
    const Eigen::Vector3d point_in_camera =
        rig[side].camera_from_hand * world_from_hand.inverse() * point_in_world;
    EXPECT_NEAR((point_in_camera - Eigen::Vector3d(0, 0, 685)).norm(), 0, 1e-9);
  }
  // The two cameras are a baseline apart in the world too.
  const double baseline = (WorldFromCamera(world_from_hand, rig.left).translation() -
                           WorldFromCamera(world_from_hand, rig.right).translation())
                              .norm();
  EXPECT_NEAR(baseline, 120, 1e-6);
}

TEST(Pa10ConfigTest, JsonRoundTripAndErrors) {
  Pa10Config c = Pa10Config::Default7C();
  c.dh[6].d_mm = 80;
  c.limits[1].max_deg = 90;
  const Pa10Config back = Pa10ConfigFromJson(Pa10ConfigToJson(c), "pa10.json");
  EXPECT_EQ(back.dh[6].d_mm, 80);
  EXPECT_EQ(back.limits[1].max_deg, 90);
  EXPECT_NO_THROW(Pa10ConfigFromJson(Json{{"format", "photomodel.pa10"}, {"version", 1}}, "x"));
  Json bad = Pa10ConfigToJson(c);
  bad["dh"].erase(0);
  EXPECT_THROW(Pa10ConfigFromJson(bad, "x"), InputError);
  bad = Pa10ConfigToJson(c);
  bad["joint_limits"][2]["min_deg"] = 200;
  EXPECT_THROW(Pa10ConfigFromJson(bad, "x"), InputError);
  bad = Pa10ConfigToJson(c);
  bad["dh_params"] = 1;
  try {
    Pa10ConfigFromJson(bad, "pa10.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pa10.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace photomodel
