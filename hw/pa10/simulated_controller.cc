#include "hw/pa10/simulated_controller.h"

#include <cmath>

#include "hw/pa10/pa10_status.h"

namespace photomodel {

SimulatedPa10Controller::SimulatedPa10Controller(std::unique_ptr<Transport> transport,
                                                 Pa10Config config, Clock* clock,
                                                 SimulatedControllerOptions options)
    : transport_(std::move(transport)),
      config_(std::move(config)),
      clock_(clock),
      options_(options) {
  last_update_us_ = clock_->NowUs();
}

SimulatedPa10Controller::~SimulatedPa10Controller() { Shutdown(); }

void SimulatedPa10Controller::Run() {
  running_ = true;
  thread_ = std::thread([this] {
    while (running_) {
      try {
        ServeOne(20);
      } catch (const std::exception&) {
        break;  // the peer closed: the simulation ends
      }
    }
  });
}

void SimulatedPa10Controller::Shutdown() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

bool SimulatedPa10Controller::ServeOne(int timeout_ms) {
  ArcnetFrame bytes;
  if (!transport_->Receive(&bytes, timeout_ms)) return false;
  try {
    Handle(DecodeFrame(bytes));
  } catch (const ProtocolError&) {
    // A malformed frame gets no answer (the driver's reply timeout reports it).
  }
  return true;
}

void SimulatedPa10Controller::InjectServoAlarm(int axis, uint16_t code, int after_frames) {
  std::lock_guard lock(mutex_);
  injected_axis_ = axis;
  injected_code_ = code;
  injected_countdown_ = after_frames;
}

void SimulatedPa10Controller::InjectArmAlarm(uint16_t code, int after_frames) {
  InjectServoAlarm(-2, code, after_frames);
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

bool SimulatedPa10Controller::InControl() const {
  std::lock_guard lock(mutex_);
  return in_control_;
}

bool SimulatedPa10Controller::AnyAlarm() const {
  std::lock_guard lock(mutex_);
  return AnyAlarmLocked();
}

bool SimulatedPa10Controller::AnyAlarmLocked() const {
  if (arm_alarm_ != 0) return true;
  for (uint16_t code : servo_alarm_) {
    if (code != 0) return true;
  }
  return false;
}

int SimulatedPa10Controller::RepliesSent() const {
  std::lock_guard lock(mutex_);
  return replies_sent_;
}

std::string SimulatedPa10Controller::MessageLog() const {
  std::lock_guard lock(mutex_);
  return log_;
}

void SimulatedPa10Controller::StopAxis(int axis) {
  speeds_rad_s_[axis] = 0;
  servo_on_[axis] = false;
}

void SimulatedPa10Controller::StopAll() {
  for (int j = 0; j < kPa10Joints; ++j) StopAxis(j);
}

void SimulatedPa10Controller::RaiseServoAlarm(int axis, uint16_t code) {
  servo_alarm_[axis] = code;
  StopAxis(axis);
  for (int j = 0; j < kPa10Joints; ++j) {
    if (stop_on_other_alarm_[j]) StopAxis(j);
  }
}

void SimulatedPa10Controller::Advance(int64_t now_us) {
  const double dt = (now_us - last_update_us_) * 1e-6;
  last_update_us_ = now_us;
  if (dt <= 0) return;
  for (int j = 0; j < kPa10Joints; ++j) {
    if (speeds_rad_s_[j] == 0) continue;
    const double q = angles_rad_[j] + speeds_rad_s_[j] * dt;
    const double lo = config_.MinRad(j), hi = config_.MaxRad(j);
    if (q > hi + options_.angle_tolerance_rad || q < lo - options_.angle_tolerance_rad) {
      angles_rad_[j] = q > hi ? hi : lo;
      limit_bits_[j] =
          q > hi ? servo_status::kPositiveAngleLimit : servo_status::kNegativeAngleLimit;
      RaiseServoAlarm(j, servo_alarm::kPositionLimit);
    } else {
      angles_rad_[j] = q;
    }
  }
}

void SimulatedPa10Controller::ApplyMotionCommand(const MotionCommand& command) {
  if (!in_control_ || arm_alarm_ != 0) {
    StopAll();  // outside control mode commands are answered but not executed
    return;
  }
  for (int j = 0; j < kPa10Joints; ++j) {
    const ServoCommandWords& a = command.axes[j];
    stop_on_other_alarm_[j] = a.status & servo_command::kStopOnOtherAxisAlarm;
    if (servo_alarm_[j] != 0) continue;  // an alarmed axis stays stopped until cleared
    servo_on_[j] = a.status & servo_command::kServoPowerOn;
    const bool moving = servo_on_[j] && !(a.status & servo_command::kBrakeOn) &&
                        !(a.status & servo_command::kTorqueCommand);  // no torque model: holds
    const double v = moving ? CountsToSpeed(a.speed) : 0.0;
    if (std::abs(v) > config_.MaxSpeedRadS(j) + options_.speed_tolerance_rad_s) {
      RaiseServoAlarm(j, servo_alarm::kOverVelocity);
      continue;
    }
    speeds_rad_s_[j] = j == options_.runaway_axis && moving ? options_.runaway_speed_rad_s : v;
  }
  bool any_servo_alarm = false;
  for (uint16_t code : servo_alarm_) any_servo_alarm = any_servo_alarm || code != 0;
  for (int j = 0; j < kPa10Joints && any_servo_alarm; ++j) {
    if (stop_on_other_alarm_[j]) StopAxis(j);
  }
}

MotionReply SimulatedPa10Controller::Reply() const {
  MotionReply reply;
  for (int j = 0; j < kPa10Joints; ++j) {
    uint16_t status = limit_bits_[j] | servo_alarm_[j];
    if (!servo_on_[j]) status |= servo_status::kPowerOff;
    if (!in_control_ || servo_alarm_[j] != 0) status |= servo_status::kUncontrollable;
    ServoReplyWords& w = reply.axes[j];
    w.status = status;
    w.angle = AngleToCounts(angles_rad_[j]);
    w.speed = SpeedToCounts(speeds_rad_s_[j]);
    w.torque = TorqueToCounts(j, options_.torque_per_speed * speeds_rad_s_[j]);
  }
  reply.arm_status = arm_alarm_;
  if (in_control_) reply.arm_status |= arm_status::kPower100VOn;
  if (!in_control_ || arm_alarm_ != 0) reply.arm_status |= arm_status::kUncontrollable;
  return reply;
}

void SimulatedPa10Controller::Handle(const Pa10Frame& frame) {
  std::lock_guard lock(mutex_);
  if (frame.receiver != options_.node_id) return;  // not for us
  log_ += IsPa10MessageType(frame.type) ? static_cast<char>(frame.type) : '?';
  const int64_t now = clock_->NowUs();
  Advance(now);
  if (in_control_ && now - last_reply_us_ > options_.watchdog_us) {
    arm_alarm_ = arm_alarm::kHostTimeout;  // the host was late: stop, brakes on
    StopAll();
    in_control_ = false;
  }
  if (injected_axis_ != -1 && injected_countdown_-- <= 0) {
    if (injected_axis_ == -2) {
      arm_alarm_ = injected_code_;
      StopAll();
    } else {
      RaiseServoAlarm(injected_axis_, injected_code_);
    }
    injected_axis_ = -1;
  }

  Pa10Frame answer;
  answer.sender = options_.node_id;
  answer.receiver = frame.sender;
  answer.frame_number = frame.frame_number;
  answer.type = frame.type;
  switch (frame.type) {
    case static_cast<uint8_t>(Pa10MessageType::kStartControl):
      in_control_ = true;
      break;
    case static_cast<uint8_t>(Pa10MessageType::kStartBrakeRelease):
      break;  // what the real controller does with it is unknown (hw/README.md)
    case static_cast<uint8_t>(Pa10MessageType::kMotionCommand):
      ApplyMotionCommand(DecodeMotionCommand(frame));
      answer.data = MotionReplyData(Reply());
      break;
    case static_cast<uint8_t>(Pa10MessageType::kStopControl):
      StopAll();
      in_control_ = false;
      break;
    case static_cast<uint8_t>(Pa10MessageType::kClearAlarm): {
      const uint16_t axis = DecodeClearAlarm(frame);  // 1-based, as the driver numbers them
      if (axis >= 1 && axis <= kPa10Joints) {
        servo_alarm_[axis - 1] = 0;
        limit_bits_[axis - 1] = 0;
      }
      arm_alarm_ = 0;
      break;
    }
    default:
      return;  // unknown type: no answer
  }

  if (reply_budget_ == 0) return;
  if (reply_budget_ > 0) --reply_budget_;
  transport_->Send(EncodeFrame(answer));
  ++replies_sent_;
  last_reply_us_ = now;
}

}  // namespace photomodel
