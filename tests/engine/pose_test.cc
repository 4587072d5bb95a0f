#include "engine/pose.h"

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/rng.h"

namespace photomodel {
namespace {

TEST(PoseTest, PoseTransformRoundTrip) {
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d e(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    if (e.norm() >= 1) e *= 0.99 / e.norm();
    const Pose p{rng.Uniform(-200, 200), rng.Uniform(-200, 200), rng.Uniform(500, 900),
                 e.x(), e.y(), e.z()};
    const Pose back = TransformToPose(PoseToTransform(p));
    for (int k = 0; k < Pose::kDimensions; ++k) EXPECT_NEAR(back[k], p[k], 1e-9) << k;
  }
}

TEST(PoseTest, QuaternionSignIsChosenSoThatE0IsNonNegative) {
  // A rotation of 270 degrees about z is the quaternion (cos 135, 0, 0, sin 135) with e0 < 0;
  // its pose must be the equivalent -q with e0 >= 0, i.e. -90 degrees.
  RigidTransform t = RigidTransform::Identity();
  t.linear() = Eigen::AngleAxisd(3 * M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Pose p = TransformToPose(t);
  EXPECT_NEAR(p.e3, -std::sin(M_PI / 4), 1e-12);
  EXPECT_NEAR(InPlaneAngleDeg(p), -90.0, 1e-9);
}

TEST(PoseTest, VectorPartAboveOneIsNormalizedToAHalfTurnOrRejected) {
  const Pose p{0, 0, 685, 0, 0, 1.5};
  const RigidTransform t = PoseToTransform(p, QuaternionOverflow::kNormalize);
  EXPECT_NEAR(InPlaneAngleDeg(TransformToPose(t)), 180.0, 1e-9);
  EXPECT_THROW(PoseToTransform(p, QuaternionOverflow::kReject), InputError);
  EXPECT_THROW(ValidatePose(p, "pose"), InputError);
  EXPECT_NO_THROW(ValidatePose(Pose{0, 0, 685, 0, 0, 1.0}, "pose"));
}

TEST(PoseTest, ErrorsAndAngles) {
  const Pose a = PoseFromEulerDeg(0, 0, 685, 30);
  const Pose b = PoseFromEulerDeg(3, 4, 685, 40, 5);
  EXPECT_NEAR(TranslationErrorMm(a, b), 5.0, 1e-9);
  EXPECT_NEAR(InPlaneAngleDeg(a), 30.0, 1e-9);
  EXPECT_NEAR(TiltDeg(b), 5.0, 1e-6);
  EXPECT_NEAR(InPlaneErrorDeg(PoseFromEulerDeg(0, 0, 0, 179), PoseFromEulerDeg(0, 0, 0, -179)), -2.0, 1e-9);
  EXPECT_NEAR(RotationErrorDeg(a, PoseFromEulerDeg(0, 0, 685, 30)), 0.0, 1e-6);
  EXPECT_NEAR(RotationErrorDeg(a, PoseFromEulerDeg(0, 0, 685, 50)), 20.0, 1e-6);
}

TEST(PoseTest, TurnedAboutModelZKeepsTheOriginAndTurnsTheModel) {
  const Pose p = PoseFromEulerDeg(12, -7, 690, 30, 4, -3);
  const Pose half = TurnedAboutModelZ(p, 180);
  EXPECT_NEAR(TranslationErrorMm(half, p), 0, 1e-9);
  EXPECT_NEAR(RotationErrorDeg(half, p), 180, 1e-6);
  EXPECT_NEAR(RotationErrorDeg(TurnedAboutModelZ(half, 180), p), 0, 1e-6);
  EXPECT_NEAR(RotationErrorDeg(TurnedAboutModelZ(p, 90), p), 90, 1e-6);
  // Flat on the table, a turn about the model's z axis is an in-plane turn.
  EXPECT_NEAR(std::abs(InPlaneErrorDeg(TurnedAboutModelZ(PoseFromEulerDeg(0, 0, 685, 30), 180),
                                       PoseFromEulerDeg(0, 0, 685, 30))),
              180, 1e-6);
}

}  // namespace
}  // namespace photomodel
