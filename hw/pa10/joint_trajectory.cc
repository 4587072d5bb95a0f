#include "hw/pa10/joint_trajectory.h"

#include <algorithm>
#include <cmath>

namespace photomodel {

// With c = duration - accel time (the cruise rate is 1/c) and Ta the ramp time, joint j peaks at
// D_j / c and accelerates at D_j / (Ta c). So c >= V = max D_j / v_j and Ta c >= A =
// max D_j / a_j; the duration c + A / c is shortest at c = max(V, sqrt(A)) (Ta = c there: a
// triangle).
JointTrajectory::JointTrajectory(const Pa10Config& config, const JointVector& from,
                                 const JointVector& to, double speed_fraction)
    : from_(from) {
  double v_time = 0, a_time2 = 0;
  for (int j = 0; j < kPa10Joints; ++j) {
    delta_[j] = to[j] - from[j];
    const double d = std::abs(delta_[j]);
    v_time = std::max(v_time, d / (config.MaxSpeedRadS(j) * speed_fraction));
    a_time2 = std::max(a_time2, d / config.MaxAccelRadS2(j));
  }
  if (a_time2 <= 0) return;  // no motion
  const double c = std::max(v_time, std::sqrt(a_time2));
  accel_s_ = a_time2 / c;
  duration_s_ = c + accel_s_;
  cruise_rate_ = 1.0 / c;
}

double JointTrajectory::S(double t) const {
  if (duration_s_ <= 0 || t >= duration_s_) return 1.0;
  if (t <= 0) return 0.0;
  const double ramp = accel_s_ / cruise_rate_;  // Ta * c
  if (t < accel_s_) return 0.5 * t * t / ramp;
  if (t > duration_s_ - accel_s_) {
    const double left = duration_s_ - t;
    return 1.0 - 0.5 * left * left / ramp;
  }
  return (t - 0.5 * accel_s_) * cruise_rate_;
}

double JointTrajectory::Rate(double t) const {
  if (duration_s_ <= 0 || t <= 0 || t >= duration_s_) return 0.0;
  if (t < accel_s_) return cruise_rate_ * t / accel_s_;
  if (t > duration_s_ - accel_s_) return cruise_rate_ * (duration_s_ - t) / accel_s_;
  return cruise_rate_;
}

JointVector JointTrajectory::Angles(double t) const {
  JointVector q;
  const double s = S(t);
  for (int j = 0; j < kPa10Joints; ++j) q[j] = from_[j] + s * delta_[j];
  return q;
}

JointVector JointTrajectory::Speeds(double t) const {
  JointVector v;
  const double rate = Rate(t);
  for (int j = 0; j < kPa10Joints; ++j) v[j] = rate * delta_[j];
  return v;
}

}  // namespace photomodel
