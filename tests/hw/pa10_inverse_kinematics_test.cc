// Inverse kinematics: hand poses from random joint angles are reached again from a perturbed
// start, within the limits; unreachable poses are refused with the residual.
#include "hw/pa10/pa10_inverse_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "hw/pa10/pa10_kinematics.h"

namespace photomodel {
namespace {

TEST(Pa10InverseKinematicsTest, ReachesPosesOfRandomAnglesFromAPerturbedStart) {
  Pa10Config config = Pa10Config::Default7C();
  config.flange_from_hand.translation() = Eigen::Vector3d(20, -35, 95);
  config.flange_from_hand.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).matrix();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q, seed;
    for (int j = 0; j < kPa10Joints; ++j) {
      const double half = 0.6 * DegToRad(std::min(config.limits[j].max_deg, 150.0));
      q[j] = half * unit(rng);
      seed[j] = q[j] + DegToRad(10) * unit(rng);
    }
    q[3] = DegToRad(40 + 50 * std::abs(unit(rng)));  // an elbow away from the stretched singularity
    const RigidTransform target = WorldFromHand(config, q);
    std::string why;
    const std::optional<JointVector> solution = SolveHandPose(config, target, seed, &why);
    ASSERT_TRUE(solution) << "trial " << trial << ": " << why;
    EXPECT_TRUE(config.WithinLimits(*solution));
    const RigidTransform reached = WorldFromHand(config, *solution);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 0.01) << "trial " << trial;
    EXPECT_LT(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle(), 1e-5);
  }
}

TEST(Pa10InverseKinematicsTest, UnreachablePosesAreRefusedWithTheResidual) {
  const Pa10Config config = Pa10Config::Default7C();
  RigidTransform far = RigidTransform::Identity();
  far.translation() = Eigen::Vector3d(3000, 0, 500);  // the arm reaches about 1 m from S2
  std::string why;
  EXPECT_FALSE(SolveHandPose(config, far, {}, &why));
  EXPECT_NE(why.find("no joint angles within the limits reach the hand pose"), std::string::npos);
  EXPECT_NE(why.find("mm and"), std::string::npos) << why;
}

}  // namespace
}  // namespace photomodel
