// The PA10 over its controller's ARCNET protocol (arcnet_packet.h): start control and brake
// release, then one motion command per 2 ms cycle, each answered by the controller with every
// axis's status, angle, speed and torque. The driver's watchdog: a reply that does not come
// within the reply timeout stops the arm; so do an alarm bit and a reported angle or speed
// outside the limits. Every outcome is reported in MoveResult.
#pragma once

#include <memory>
#include <optional>

#include "hw/pa10/arcnet_packet.h"
#include "hw/pa10/arm.h"
#include "hw/pa10/clock.h"
#include "hw/pa10/transport.h"

namespace photomodel {

struct Pa10DriverOptions {
  uint8_t node_id = 1;             // our ARCNET node
  uint8_t controller_id = 2;       // the controller's node
  int64_t cycle_us = 2000;         // the controller's 2 ms cycle
  int reply_timeout_ms = 20;       // no reply within this: stop and report
  double speed_margin = 1.02;      // a reported speed above limit * margin is a breach
  double angle_margin_rad = 1e-3;  // a reported angle beyond a limit by more than this is a breach
  double arrival_tolerance_rad = 1e-4;
  void Validate() const;
};

class Pa10ArcnetArm : public Arm {
 public:
  Pa10ArcnetArm(std::unique_ptr<Transport> transport, Pa10Config config, Clock* clock,
                Pa10DriverOptions options = {});

  std::string Describe() const override;
  const Pa10Config& Config() const override { return config_; }
  void Start() override;
  void Stop() override;
  void ClearAlarm() override;
  ArmState State() override;
  MoveResult MoveTo(const JointVector& target_rad, double speed_fraction) override;

 private:
  // Sends one request and waits for its reply; nullopt with `error` set on timeout or a bad reply
  // (`*protocol` tells which).
  std::optional<ArcnetPacket> Transact(Pa10MessageType type,
                                       const std::array<AxisWords, kPa10Joints>& axes,
                                       std::string* error, bool* protocol);
  ArmState StateFrom(const ArcnetPacket& reply) const;
  // Stops (best effort) and fills `result`.
  void Abort(MoveOutcome outcome, const std::string& message, MoveResult* result);
  std::string CheckReported(const ArmState& state) const;

  std::unique_ptr<Transport> transport_;
  Pa10Config config_;
  Clock* clock_;
  Pa10DriverOptions options_;
  uint16_t frame_counter_ = 0;
  ArmState last_state_;
};

}  // namespace photomodel
