// A simulated MHI PA10 controller on the far end of a Transport: it answers every request with
// the per-axis status, angle, speed and torque words, integrates motion commands over the 2 ms
// cycle, enforces joint and speed limits, and runs the controller-side watchdog (a moving arm
// whose next motion command is late stops with a watchdog alarm). Tests drive the real driver
// against it over a socket pair.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "hw/pa10/arcnet_packet.h"
#include "hw/pa10/clock.h"
#include "hw/pa10/pa10_config.h"
#include "hw/pa10/transport.h"

namespace photomodel {

struct SimulatedControllerOptions {
  uint8_t node_id = 2;              // our ARCNET node id
  int64_t cycle_us = 2000;          // each motion command moves the axes by speed * cycle
  int64_t watchdog_us = 20000;      // a moving arm stops if no motion command for this long
  double limit_tolerance = 1e-6;    // rad, rad/s: slack on the limits for rounding of the words
  double speed_error_factor = 1.0;  // fault injection: axes run at this times the commanded speed
};

// Alarm codes the simulation reports in the status word's upper byte (assumed, hw/README.md).
namespace alarm_code {
constexpr uint8_t kWatchdog = 0x10;
constexpr uint8_t kJointLimit = 0x20;
constexpr uint8_t kSpeedLimit = 0x21;
constexpr uint8_t kInjected = 0x7f;
}  // namespace alarm_code

class SimulatedPa10Controller {
 public:
  SimulatedPa10Controller(std::unique_ptr<Transport> transport, Pa10Config config, Clock* clock,
                          SimulatedControllerOptions options = {});
  ~SimulatedPa10Controller();
  SimulatedPa10Controller(const SimulatedPa10Controller&) = delete;
  SimulatedPa10Controller& operator=(const SimulatedPa10Controller&) = delete;

  // Serves requests on a background thread until Shutdown() (or destruction).
  void Run();
  void Shutdown();
  // Handles at most one request; false if none came within `timeout_ms`.
  bool ServeOne(int timeout_ms);

  // After `after_requests` more requests, the next finds an alarm on `axis` (0-based) with `code`.
  void InjectAlarm(int axis, uint8_t code = alarm_code::kInjected, int after_requests = 0);
  // Answers only this many more requests, then stays silent (-1: always answer).
  void SetReplyBudget(int replies);

  JointVector Angles() const;
  bool Moving() const;
  bool AnyAlarm() const;
  int RepliesSent() const;

 private:
  void Handle(const ArcnetPacket& request);
  void RaiseAlarm(int axis, uint16_t bit, uint8_t code);  // also stops the arm
  void StopArm();

  std::unique_ptr<Transport> transport_;
  Pa10Config config_;
  Clock* clock_;
  SimulatedControllerOptions options_;

  mutable std::mutex mutex_;
  JointVector angles_rad_{};
  JointVector speeds_rad_s_{};
  std::array<uint16_t, kPa10Joints> alarm_bits_{};
  std::array<uint8_t, kPa10Joints> alarm_codes_{};
  bool servo_on_ = false;
  bool brakes_released_ = false;
  bool watchdog_armed_ = false;
  int64_t last_motion_us_ = 0;
  int reply_budget_ = -1;
  int replies_sent_ = 0;
  int injected_axis_ = -1;
  uint8_t injected_code_ = 0;
  int injected_countdown_ = 0;

  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace photomodel
