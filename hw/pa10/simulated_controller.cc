#include "hw/pa10/simulated_controller.h"

#include <cmath>

namespace photomodel {

SimulatedPa10Controller::SimulatedPa10Controller(std::unique_ptr<Transport> transport,
                                                 Pa10Config config, Clock* clock,
                                                 SimulatedControllerOptions options)
    : transport_(std::move(transport)),
      config_(std::move(config)),
      clock_(clock),
      options_(options) {}

SimulatedPa10Controller::~SimulatedPa10Controller() { Shutdown(); }

void SimulatedPa10Controller::Run() {
  running_ = true;
  thread_ = std::thread([this] {
    while (running_) {
      try {
        ServeOne(20);
      } catch (const std::exception&) {
        break;  // peer closed or malformed traffic: the simulation ends
      }
    }
  });
}

void SimulatedPa10Controller::Shutdown() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

bool SimulatedPa10Controller::ServeOne(int timeout_ms) {
  ArcnetBytes bytes;
  if (!transport_->Receive(&bytes, timeout_ms)) return false;
  Handle(DecodePacket(bytes.data(), bytes.size()));
  return true;
}

void SimulatedPa10Controller::InjectAlarm(int axis, uint8_t code, int after_requests) {
  std::lock_guard lock(mutex_);
  injected_axis_ = axis;
  injected_code_ = code;
  injected_countdown_ = after_requests;
}

void SimulatedPa10Controller::SetReplyBudget(int replies) {
  std::lock_guard lock(mutex_);
  reply_budget_ = replies;
}

JointVector SimulatedPa10Controller::Angles() const {
  std::lock_guard lock(mutex_);
  return angles_rad_;
}

bool SimulatedPa10Controller::Moving() const {
  std::lock_guard lock(mutex_);
  for (double v : speeds_rad_s_) {
    if (v != 0) return true;
  }
  return false;
}

bool SimulatedPa10Controller::AnyAlarm() const {
  std::lock_guard lock(mutex_);
  for (uint16_t b : alarm_bits_) {
    if (b) return true;
  }
  return false;
}

int SimulatedPa10Controller::RepliesSent() const {
  std::lock_guard lock(mutex_);
  return replies_sent_;
}

void SimulatedPa10Controller::StopArm() {
  speeds_rad_s_ = {};
  servo_on_ = false;
  brakes_released_ = false;
  watchdog_armed_ = false;
}

void SimulatedPa10Controller::RaiseAlarm(int axis, uint16_t bit, uint8_t code) {
  alarm_bits_[axis] |= axis_status::kAlarm | bit;
  alarm_codes_[axis] = code;
  StopArm();
}

void SimulatedPa10Controller::Handle(const ArcnetPacket& request) {
  std::lock_guard lock(mutex_);
  if (request.receiver != options_.node_id) return;  // not for us
  const int64_t now = clock_->NowUs();
  if (watchdog_armed_ && now - last_motion_us_ > options_.watchdog_us) {
    for (int j = 0; j < kPa10Joints; ++j)
      RaiseAlarm(j, axis_status::kWatchdog, alarm_code::kWatchdog);
  }
  if (injected_axis_ >= 0 && injected_countdown_-- <= 0) {
    RaiseAlarm(injected_axis_, 0, injected_code_);
    injected_axis_ = -1;
  }
  bool alarm = false;
  for (uint16_t b : alarm_bits_) alarm = alarm || b != 0;

  switch (static_cast<Pa10MessageType>(request.type)) {
    case Pa10MessageType::kStartControl:
      if (!alarm) servo_on_ = true;
      break;
    case Pa10MessageType::kBrakeRelease:
      if (!alarm && servo_on_) brakes_released_ = true;
      break;
    case Pa10MessageType::kMotionCommand: {
      if (alarm || !servo_on_ || !brakes_released_) break;  // ignored: status tells the driver
      bool any_speed = false;
      for (int j = 0; j < kPa10Joints && servo_on_; ++j) {
        const double v = WordToSpeed(request.axes[j].speed);
        if (std::abs(v) > config_.MaxSpeedRadS(j) + options_.limit_tolerance) {
          RaiseAlarm(j, axis_status::kSpeedLimit, alarm_code::kSpeedLimit);
          break;
        }
        speeds_rad_s_[j] = v * options_.speed_error_factor;
        any_speed = any_speed || v != 0;
      }
      if (!servo_on_) break;
      const double dt = options_.cycle_us * 1e-6;
      for (int j = 0; j < kPa10Joints; ++j) {
        double q = angles_rad_[j] + speeds_rad_s_[j] * dt;
        const double lo = config_.MinRad(j), hi = config_.MaxRad(j);
        if (q < lo - options_.limit_tolerance || q > hi + options_.limit_tolerance) {
          angles_rad_[j] = q < lo ? lo : hi;
          RaiseAlarm(j, axis_status::kJointLimit, alarm_code::kJointLimit);
          break;
        }
        angles_rad_[j] = q;
      }
      if (servo_on_) {
        watchdog_armed_ = any_speed;
        last_motion_us_ = now;
      }
      break;
    }
    case Pa10MessageType::kStop:
      StopArm();
      break;
    case Pa10MessageType::kClearAlarm:
      alarm_bits_ = {};
      alarm_codes_ = {};
      break;
    case Pa10MessageType::kStatusRequest:
    default:
      break;
  }

  if (reply_budget_ == 0) return;
  if (reply_budget_ > 0) --reply_budget_;
  ArcnetPacket reply;
  reply.sender = options_.node_id;
  reply.receiver = request.sender;
  reply.frame_counter = request.frame_counter;
  reply.type = request.type | static_cast<uint8_t>(Pa10MessageType::kReplyFlag);
  for (int j = 0; j < kPa10Joints; ++j) {
    uint16_t status =
        alarm_bits_[j] | static_cast<uint16_t>(alarm_codes_[j] << axis_status::kAlarmCodeShift);
    if (servo_on_) status |= axis_status::kServoOn;
    if (brakes_released_) status |= axis_status::kBrakeReleased;
    reply.axes[j].status = status;
    reply.axes[j].angle = AngleToWord(angles_rad_[j]);
    reply.axes[j].speed = SpeedToWord(speeds_rad_s_[j]);
    reply.axes[j].torque = TorqueToWord(2.0 * speeds_rad_s_[j]);  // a viscous-friction stand-in
  }
  transport_->Send(EncodePacket(reply));
  ++replies_sent_;
}

}  // namespace photomodel
