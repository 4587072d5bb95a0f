// The PA10 over its controller's ARCNET protocol (arcnet_packet.h). The controller takes joint
// velocities, so a move is a joint-space trajectory (joint_trajectory.h) sampled every 2 ms
// cycle: start control ('S'), optionally start brake release ('T'), a motion command ('C') with
// brakes on to read where the arm is, then one velocity command per cycle with the brakes
// released (trajectory speed plus a correction towards the trajectory's angle), a last command
// with the brakes on, and stop control ('E'). Every command is answered; the next must follow
// the answer within the controller's 10 ms watchdog. The driver stops the arm and reports when a
// reply is late or missing, malformed or out of sequence, carries an alarm, or shows an angle or
// speed outside the limits, and when its own cycle was late (the controller will have stopped).
#pragma once

#include <memory>
#include <optional>

#include "hw/pa10/arcnet_packet.h"
#include "hw/pa10/arm.h"
#include "hw/pa10/clock.h"
#include "hw/pa10/transport.h"

namespace photomodel {

struct Pa10DriverOptions {
  uint8_t node_id = kPa10HostNode;
  uint8_t controller_id = kPa10ControllerNode;
  int64_t cycle_us = 2000;      // the controller's communication cycle
  int64_t watchdog_us = 10000;  // the controller's: a command must follow each reply within it
  int reply_timeout_ms = 10;    // a reply not within this is "no reply"
  // Send 'T' after 'S'. Off by default: the public driver defines it but never sends it (it
  // releases the brakes through the motion command's brake bit); hw/README.md.
  bool send_start_brake_release = false;
  // Set every axis's "stop on another axis's alarm" bit (the public driver leaves it clear).
  bool stop_all_axes_on_alarm = false;
  double position_gain_per_s = 20;  // correction towards the trajectory's angle
  double speed_margin = 1.02;       // a reported speed above limit * margin is a breach
  double angle_margin_rad = 1e-3;   // a reported angle beyond a limit by more than this is one
  double arrival_tolerance_rad = 1e-4;
  int settle_cycles = 250;  // after the trajectory, at most this many cycles to arrive
  void Validate() const;
};

class Pa10ArcnetArm : public Arm {
 public:
  Pa10ArcnetArm(std::unique_ptr<Transport> transport, Pa10Config config, Clock* clock,
                Pa10DriverOptions options = {});

  std::string Describe() const override;
  const Pa10Config& Config() const override { return config_; }
  // Reads the arm's state (S, one braked C, E) and enables moves; throws ArmError on an alarm
  // or a silent controller.
  void Start() override;
  void Stop() override;
  // One clear alarm ('A') per axis (numbered 1..7, as the public driver does), then a fresh read.
  void ClearAlarm() override;
  // A fresh read (S, one braked C, E).
  ArmState State() override;
  MoveResult MoveTo(const JointVector& target_rad, double speed_fraction) override;

 private:
  struct Failure {
    MoveOutcome outcome;
    std::string message;
  };
  // Sends one frame and waits for its answer (same frame number, from the controller); for a
  // motion command also decodes the reply into last_state_.
  std::optional<Failure> Exchange(Pa10MessageType type, std::vector<uint8_t> data);
  std::optional<Failure> SendCommand(const JointVector& speeds_rad_s, bool brakes_on);
  std::optional<Failure> ReadFresh();  // S, braked C, E
  void UpdateState(const MotionReply& reply, bool brakes_on);
  std::string CheckReported() const;
  // Brakes on and stop control (best effort), then fills `result`.
  void Abort(const Failure& failure, MoveResult* result);

  std::unique_ptr<Transport> transport_;
  Pa10Config config_;
  Clock* clock_;
  Pa10DriverOptions options_;
  uint8_t frame_number_ = 0;
  bool started_ = false;
  bool in_control_ = false;
  bool command_brakes_on_ = true;         // of the motion command being exchanged
  std::optional<int64_t> last_reply_us_;  // while in control: when the last answer came
  ArmState last_state_;
};

}  // namespace photomodel
