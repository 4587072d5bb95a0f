// The trapezoidal joint-space profile: endpoints, synchronised arrival, speed and acceleration
// bounds, triangular profiles for short moves.
#include "hw/pa10/joint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace photomodel {
namespace {

TEST(JointTrajectoryTest, TrapezoidWithinSpeedAndAccelerationLimits) {
  const Pa10Config config = Pa10Config::Default7C();
  JointVector from{}, to{};
  to[1] = DegToRad(20);   // S2: 57 deg/s, 228 deg/s^2
  to[3] = DegToRad(-30);  // E1: 114 deg/s, 456 deg/s^2
  const JointTrajectory t(config, from, to, 0.5);
  // S2 limits: cruise 28.5 deg/s for 20/28.5 s, ramps of (20/228) / (20/28.5) = 0.125 s.
  EXPECT_NEAR(t.AccelerationTimeS(), 0.125, 1e-9);
  EXPECT_NEAR(t.DurationS(), 20.0 / 28.5 + 0.125, 1e-9);
  EXPECT_EQ(t.Angles(0), from);
  for (int j = 0; j < kPa10Joints; ++j) EXPECT_NEAR(t.Angles(t.DurationS())[j], to[j], 1e-12);
  EXPECT_NEAR(t.Speeds(0.5 * t.DurationS())[1], DegToRad(28.5), 1e-9);  // cruising
  const double dt = 1e-4;
  for (double time = 0; time < t.DurationS(); time += dt) {
    const JointVector v = t.Speeds(time), v2 = t.Speeds(time + dt);
    for (int j = 0; j < kPa10Joints; ++j) {
      EXPECT_LE(std::abs(v[j]), 0.5 * config.MaxSpeedRadS(j) + 1e-9);
      EXPECT_LE(std::abs(v2[j] - v[j]) / dt, config.MaxAccelRadS2(j) * (1 + 1e-6));
      // Speeds integrate to the angles (the trapezoid rule is exact but at the ramps' ends).
      const double moved = t.Angles(time + dt)[j] - t.Angles(time)[j];
      EXPECT_NEAR(moved, 0.5 * (v[j] + v2[j]) * dt, 1e-8);
    }
    // Both joints on the same straight line: E1 moves -1.5 x S2.
    EXPECT_NEAR(t.Angles(time)[3], -1.5 * t.Angles(time)[1], 1e-12);
  }
}

TEST(JointTrajectoryTest, ShortMovesAreTriangularAndNoMoveTakesNoTime) {
  const Pa10Config config = Pa10Config::Default7C();
  JointVector to{};
  to[0] = DegToRad(1);  // 1 deg at 228 deg/s^2: 2 sqrt(1/228) = 0.132 s, peak 15.1 deg/s
  const JointTrajectory t(config, {}, to, 1.0);
  EXPECT_NEAR(t.DurationS(), 2 * std::sqrt(1.0 / 228), 1e-9);
  EXPECT_NEAR(t.AccelerationTimeS(), 0.5 * t.DurationS(), 1e-9);
  EXPECT_NEAR(t.Speeds(0.5 * t.DurationS())[0], DegToRad(std::sqrt(228.0)), 1e-9);
  const JointTrajectory none(config, to, to, 1.0);
  EXPECT_EQ(none.DurationS(), 0);
  EXPECT_EQ(none.Angles(0.3), to);
}

}  // namespace
}  // namespace photomodel
