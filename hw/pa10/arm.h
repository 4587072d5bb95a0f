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
  JointVector torques_nm{};      // motor torques as the controller reports them
  bool servo_on = false;         // every servo powered (as last reported)
  bool brakes_released = false;  // as last commanded (the controller does not report brakes)
  bool alarm = false;
  std::string alarm_text;    // which axis and which alarm, with its description, when `alarm`
  std::string warning_text;  // angle limits reached, supply temperature
  // The controller's raw status words of its last reply (pa10_status.h decodes them).
  std::array<uint16_t, kPa10Joints> servo_status{};
  uint16_t arm_status = 0;
};

enum class MoveOutcome {
  kReached,        // at the target within tolerance
  kRejected,       // not started: target outside the joint limits, bad speed, arm not ready
  kNoReply,        // the controller did not answer within the reply timeout: stop sent
  kAlarm,          // the controller reported an alarm (incl. its watchdog): stop sent
  kLimitBreach,    // a reported angle or speed outside the limits: stop sent
  kProtocolError,  // malformed or out-of-sequence reply: stop sent
  kCommTimeout,    // our cycle came later than the controller's watchdog allows: stop sent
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
  // Checks that the arm answers without an alarm and enables moves; throws ArmError otherwise.
  virtual void Start() = 0;
  // Disables moves (and brakes, ending control, if a move was cut short). Never throws for a
  // silent controller (it is already stopping).
  virtual void Stop() = 0;
  virtual void ClearAlarm() = 0;
  virtual ArmState State() = 0;
  // Moves all joints along a straight line in joint space, arriving together, each joint at most
  // `speed_fraction` (0, 1] of its speed limit (trapezoidal speed profile, joint_trajectory.h).
  virtual MoveResult MoveTo(const JointVector& target_rad, double speed_fraction) = 0;
};

// Checks a target against the limits; returns an empty string when fine, else the reason.
std::string CheckTarget(const Pa10Config& config, const JointVector& target_rad,
                        double speed_fraction);

}  // namespace photomodel
