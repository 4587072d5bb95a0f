#include "hw/pa10/simulated_arm.h"

#include <algorithm>
#include <cmath>

namespace photomodel {

constexpr double kCycleS = 0.002;

int MoveCycles(const Pa10Config& config, const JointVector& from, const JointVector& to,
               double speed_fraction, double cycle_s) {
  double duration_s = 0;
  for (int j = 0; j < kPa10Joints; ++j) {
    duration_s =
        std::max(duration_s, std::abs(to[j] - from[j]) / (config.MaxSpeedRadS(j) * speed_fraction));
  }
  return static_cast<int>(std::ceil(duration_s / cycle_s - 1e-9));
}

SimulatedArm::SimulatedArm(Pa10Config config, JointVector initial_rad)
    : config_(std::move(config)) {
  config_.Validate("simulated arm");
  state_.angles_rad = initial_rad;
}

void SimulatedArm::Start() {
  if (state_.alarm)
    throw ArmError("simulated PA10: alarm active (" + state_.alarm_text + "), clear it first");
  state_.servo_on = true;
  state_.brakes_released = true;
}

void SimulatedArm::Stop() {
  state_.speeds_rad_s = {};
  state_.servo_on = false;
  state_.brakes_released = false;
}

void SimulatedArm::ClearAlarm() {
  state_.alarm = false;
  state_.alarm_text.clear();
}

void SimulatedArm::InjectAlarm(std::string text, int after_cycles) {
  pending_alarm_ = std::move(text);
  alarm_after_cycles_ = after_cycles;
}

MoveResult SimulatedArm::MoveTo(const JointVector& target, double speed_fraction) {
  MoveResult result;
  if (const std::string why = CheckTarget(config_, target, speed_fraction); !why.empty()) {
    result.outcome = MoveOutcome::kRejected;
    result.message = why;
  } else if (!state_.servo_on || !state_.brakes_released || state_.alarm) {
    result.outcome = MoveOutcome::kRejected;
    result.message = "arm not started (servo off, brakes on or alarm)";
  } else {
    const JointVector start = state_.angles_rad;
    const int cycles = MoveCycles(config_, start, target, speed_fraction, kCycleS);
    for (int k = 1; k <= cycles; ++k) {
      if (alarm_after_cycles_ >= 0 && k > alarm_after_cycles_) {
        state_.alarm = true;
        state_.alarm_text = pending_alarm_;
        alarm_after_cycles_ = -1;
        Stop();
        result.outcome = MoveOutcome::kAlarm;
        result.message = state_.alarm_text;
        break;
      }
      const double s = static_cast<double>(k) / cycles;
      for (int j = 0; j < kPa10Joints; ++j) {
        state_.angles_rad[j] = start[j] + s * (target[j] - start[j]);
        state_.speeds_rad_s[j] = (target[j] - start[j]) / (cycles * kCycleS);
      }
      result.cycles = k;
    }
    if (result.outcome == MoveOutcome::kReached) {
      state_.angles_rad = target;
      state_.speeds_rad_s = {};
    }
  }
  result.duration_s = result.cycles * kCycleS;
  result.final_state = state_;
  return result;
}

}  // namespace photomodel
