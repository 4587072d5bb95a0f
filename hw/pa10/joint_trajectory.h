// A straight line in joint space with a trapezoidal speed profile: every joint follows the same
// normalised profile s(t) (0 -> 1), so all arrive together, and the profile is the shortest for
// which no joint exceeds its speed (speed_fraction x its limit) or its acceleration. The PA10
// takes joint velocities, so the driver samples this every cycle.
#pragma once

#include "hw/pa10/pa10_config.h"

namespace photomodel {

class JointTrajectory {
 public:
  JointTrajectory(const Pa10Config& config, const JointVector& from, const JointVector& to,
                  double speed_fraction);

  double DurationS() const { return duration_s_; }
  double AccelerationTimeS() const { return accel_s_; }
  // Angles and speeds at time t (clamped to [0, duration]).
  JointVector Angles(double t) const;
  JointVector Speeds(double t) const;

 private:
  double S(double t) const;     // normalised position
  double Rate(double t) const;  // ds/dt

  JointVector from_{};
  JointVector delta_{};
  double duration_s_ = 0;
  double accel_s_ = 0;
  double cruise_rate_ = 0;  // ds/dt between the ramps
};

}  // namespace photomodel
