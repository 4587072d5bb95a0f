// An arm without hardware: the same limits and motion law as the PA10 driver (straight line in
// joint space, 2 ms cycles, speed-limited), integrated exactly. For dry runs of capture sessions
// and tests; it never alarms unless told to.
#pragma once

#include "hw/pa10/arm.h"

namespace photomodel {

class SimulatedArm : public Arm {
 public:
  explicit SimulatedArm(Pa10Config config = Pa10Config::Default7C(), JointVector initial_rad = {});

  std::string Describe() const override { return "simulated PA10"; }
  const Pa10Config& Config() const override { return config_; }
  void Start() override;
  void Stop() override;
  void ClearAlarm() override;
  ArmState State() override { return state_; }
  MoveResult MoveTo(const JointVector& target_rad, double speed_fraction) override;

  // The next move ends with this alarm after `after_cycles` cycles (for tests of callers).
  void InjectAlarm(std::string text, int after_cycles = 0);

 private:
  Pa10Config config_;
  ArmState state_;
  std::string pending_alarm_;
  int alarm_after_cycles_ = -1;
};

// Cycles a straight-line move needs at `speed_fraction` of the limits, with a 2 ms cycle.
int MoveCycles(const Pa10Config& config, const JointVector& from, const JointVector& to,
               double speed_fraction, double cycle_s);

}  // namespace photomodel
