// A robot arm carrying the stereo rig: start (servo on, brakes released), bounded moves, stop.
// Moves return a MoveResult saying how they ended (Ceres-style summary); no reply, an alarm or a
// limit breach stops the arm and is reported there, never silently ignored.
#pragma once

#include <stdexcept>
#include <string>

#include "hw/pa10/pa10_config.h"

namespace photomodel {

// A hardware or protocol failure outside a move (start, stop, clear alarm).
class ArmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ArmState {
  JointVector angles_rad{};
  JointVector speeds_rad_s{};
  JointVector torques_nm{};
  bool servo_on = false;
  bool brakes_released = false;
  bool alarm = false;
  std::string alarm_text;  // which axis and why, when `alarm`
};

enum class MoveOutcome {
  kReached,        // at the target within tolerance
  kRejected,       // not started: target outside the joint limits, bad speed, arm not ready
  kNoReply,        // the controller did not answer within the reply timeout: stop sent
  kAlarm,          // the controller reported an alarm (incl. its watchdog): stop sent
  kLimitBreach,    // a reported angle or speed outside the limits: stop sent
  kProtocolError,  // malformed or out-of-sequence reply: stop sent
};
std::string ToString(MoveOutcome outcome);

struct MoveResult {
  MoveOutcome outcome = MoveOutcome::kReached;
  std::string message;  // human-readable detail (axis, values, limits)
  ArmState final_state;
  int cycles = 0;  // control cycles sent
  double duration_s = 0;
  bool Ok() const { return outcome == MoveOutcome::kReached; }
};

class Arm {
 public:
  virtual ~Arm() = default;
  virtual std::string Describe() const = 0;
  virtual const Pa10Config& Config() const = 0;
  // Servo on and brakes released; throws ArmError if the controller refuses or does not answer.
  virtual void Start() = 0;
  // Zero speed, brakes on. Never throws for a silent controller (it is already stopping).
  virtual void Stop() = 0;
  virtual void ClearAlarm() = 0;
  virtual ArmState State() = 0;
  // Moves all joints along a straight line in joint space, arriving together, each joint at most
  // `speed_fraction` (0, 1] of its speed limit.
  virtual MoveResult MoveTo(const JointVector& target_rad, double speed_fraction) = 0;
};

// Checks a target against the limits; returns an empty string when fine, else the reason.
std::string CheckTarget(const Pa10Config& config, const JointVector& target_rad,
                        double speed_fraction);

}  // namespace photomodel
