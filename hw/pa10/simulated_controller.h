// A simulated PA10 controller on the far end of a Transport, speaking only the protocol of
// arcnet_packet.h. Start control ('S') enters control mode; from then on every reply must be
// followed by a command within the watchdog (10 ms), else the arm stops with its brakes on and
// the communication CPU reports "communication with the host timed out". A motion command ('C')
// sets each axis's servo power, brake and speed, which holds until the next command (the angles
// integrate over the fake clock's time); it is answered with every axis's status, angle, speed
// and torque and the arm status. Stop control ('E') brakes and ends control mode; clear alarm
// ('A') clears one axis. Speeds beyond an axis's limit and angles beyond its range raise that
// axis's alarm. What the real controller answers to 'S', 'T', 'E' and 'A' is not known (the
// public driver only checks the frame number): here a bare header echoing the type.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "hw/pa10/arcnet_packet.h"
#include "hw/pa10/clock.h"
#include "hw/pa10/pa10_config.h"
#include "hw/pa10/transport.h"

namespace photomodel {

struct SimulatedControllerOptions {
  uint8_t node_id = kPa10ControllerNode;
  int64_t watchdog_us = 10000;  // a command must follow each reply within this
  double angle_tolerance_rad = 1e-6;
  double speed_tolerance_rad_s = 1 / kSpeedCountsPerRadS;  // one count: the words' rounding
  // Fault injection: this axis (0-based) runs away at this speed whatever it is commanded.
  int runaway_axis = -1;
  double runaway_speed_rad_s = 0;
  double torque_per_speed = 0.1;  // reported motor torque (N m) per rad/s: a friction stand-in
};

class SimulatedPa10Controller {
 public:
  SimulatedPa10Controller(std::unique_ptr<Transport> transport, Pa10Config config, Clock* clock,
                          SimulatedControllerOptions options = {});
  ~SimulatedPa10Controller();
  SimulatedPa10Controller(const SimulatedPa10Controller&) = delete;
  SimulatedPa10Controller& operator=(const SimulatedPa10Controller&) = delete;

  // Serves frames on a background thread until Shutdown() (or destruction) or the peer closes.
  void Run();
  void Shutdown();
  // Handles at most one frame; false if none came within `timeout_ms`.
  bool ServeOne(int timeout_ms);

  // When `after_frames` more frames have come, the next raises this alarm code on `axis`
  // (0-based), or on the communication CPU with InjectArmAlarm.
  void InjectServoAlarm(int axis, uint16_t code, int after_frames = 0);
  void InjectArmAlarm(uint16_t code, int after_frames = 0);
  // Answers only this many more frames, then stays silent (-1: always answer).
  void SetReplyBudget(int replies);

  JointVector Angles() const;
  bool Moving() const;
  bool InControl() const;
  bool AnyAlarm() const;
  int RepliesSent() const;
  // The type letters of the frames received, in order (e.g. "SCE").
  std::string MessageLog() const;

 private:
  void Handle(const Pa10Frame& frame);
  void Advance(int64_t now_us);  // integrates the held speeds up to now
  void ApplyMotionCommand(const MotionCommand& command);
  void RaiseServoAlarm(int axis, uint16_t code);  // stops that axis
  void StopAxis(int axis);
  void StopAll();
  bool AnyAlarmLocked() const;
  MotionReply Reply() const;

  std::unique_ptr<Transport> transport_;
  Pa10Config config_;
  Clock* clock_;
  SimulatedControllerOptions options_;

  mutable std::mutex mutex_;
  JointVector angles_rad_{};
  JointVector speeds_rad_s_{};
  std::array<bool, kPa10Joints> servo_on_{};
  std::array<uint16_t, kPa10Joints> servo_alarm_{};
  std::array<uint16_t, kPa10Joints> limit_bits_{};
  std::array<bool, kPa10Joints> stop_on_other_alarm_{};
  uint16_t arm_alarm_ = 0;
  bool in_control_ = false;
  int64_t last_update_us_ = 0;
  int64_t last_reply_us_ = 0;
  int reply_budget_ = -1;
  int replies_sent_ = 0;
  int injected_axis_ = -1;  // -2: the arm
  uint16_t injected_code_ = 0;
  int injected_countdown_ = 0;
  std::string log_;

  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace photomodel
