#include "hw/pa10/pa10_arcnet_arm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/error.h"
#include "hw/pa10/joint_trajectory.h"
#include "hw/pa10/pa10_status.h"

namespace photomodel {
namespace {

std::string Join(const std::string& a, const std::string& b) {
  return a.empty() ? b : b.empty() ? a : a + "; " + b;
}

std::string Hex2(uint8_t v) {
  char text[8];
  std::snprintf(text, sizeof(text), "0x%02x", v);
  return text;
}

}  // namespace

void Pa10DriverOptions::Validate() const {
  if (cycle_us <= 0) throw InputError("PA10 driver options", "cycle_us: expected > 0");
  if (watchdog_us <= cycle_us)
    throw InputError("PA10 driver options", "watchdog_us: expected more than cycle_us");
  if (reply_timeout_ms <= 0)
    throw InputError("PA10 driver options", "reply_timeout_ms: expected > 0");
  if (!(speed_margin >= 1)) throw InputError("PA10 driver options", "speed_margin: expected >= 1");
  if (!(position_gain_per_s >= 0) || position_gain_per_s * cycle_us * 1e-6 > 1)
    throw InputError("PA10 driver options", "position_gain_per_s: expected in [0, 1 / cycle]");
  if (node_id == controller_id)
    throw InputError("PA10 driver options", "node_id equals controller_id");
}

Pa10ArcnetArm::Pa10ArcnetArm(std::unique_ptr<Transport> transport, Pa10Config config, Clock* clock,
                             Pa10DriverOptions options)
    : transport_(std::move(transport)),
      config_(std::move(config)),
      clock_(clock),
      options_(options) {
  config_.Validate("PA10 config");
  options_.Validate();
}

std::string Pa10ArcnetArm::Describe() const { return "PA10 over " + transport_->Describe(); }

std::optional<Pa10ArcnetArm::Failure> Pa10ArcnetArm::Exchange(Pa10MessageType type,
                                                              std::vector<uint8_t> data) {
  Pa10Frame request;
  request.sender = options_.node_id;
  request.receiver = options_.controller_id;
  request.frame_number = frame_number_ = NextFrameNumber(frame_number_);
  request.type = static_cast<uint8_t>(type);
  request.data = std::move(data);
  const std::string what = ToString(type) + " (frame " + Hex2(request.frame_number) + ")";
  ArcnetFrame bytes;
  try {
    transport_->Send(EncodeFrame(request));
    if (!transport_->Receive(&bytes, options_.reply_timeout_ms)) {
      return Failure{MoveOutcome::kNoReply, "no reply to " + what + " within " +
                                                std::to_string(options_.reply_timeout_ms) + " ms"};
    }
  } catch (const ProtocolError& e) {
    return Failure{MoveOutcome::kProtocolError, "reply to " + what + ": " + e.what()};
  } catch (const std::runtime_error& e) {
    return Failure{MoveOutcome::kNoReply, what + ": " + e.what()};
  }
  try {
    const Pa10Frame answer = DecodeFrame(bytes);
    if (answer.sender != options_.controller_id || answer.receiver != options_.node_id ||
        answer.frame_number != request.frame_number) {
      return Failure{MoveOutcome::kProtocolError,
                     "unexpected reply to " + what + ": frame " + Hex2(answer.frame_number) +
                         " from node " + Hex2(answer.sender) + " to node " + Hex2(answer.receiver)};
    }
    if (type == Pa10MessageType::kMotionCommand) {
      UpdateState(DecodeMotionReply(answer), command_brakes_on_);
    }
  } catch (const ProtocolError& e) {
    return Failure{MoveOutcome::kProtocolError, "reply to " + what + ": " + e.what()};
  }
  if (type == Pa10MessageType::kStartControl) in_control_ = true;
  if (type == Pa10MessageType::kStopControl) {
    in_control_ = false;
    last_state_.servo_on = false;  // the answer to 'E' carries no status
    last_state_.brakes_released = false;
  }
  last_reply_us_ = in_control_ ? std::optional<int64_t>(clock_->NowUs()) : std::nullopt;
  return std::nullopt;
}

std::optional<Pa10ArcnetArm::Failure> Pa10ArcnetArm::SendCommand(const JointVector& speeds,
                                                                 bool brakes_on) {
  MotionCommand command;
  for (int j = 0; j < kPa10Joints; ++j) {
    ServoCommandWords& a = command.axes[j];
    a.status = servo_command::kServoPowerOn;
    if (brakes_on) a.status |= servo_command::kBrakeOn;
    if (options_.stop_all_axes_on_alarm) a.status |= servo_command::kStopOnOtherAxisAlarm;
    a.speed = brakes_on ? 0 : SpeedToCounts(speeds[j]);
    a.torque = a.speed;  // the public driver writes the one command value into both words
  }
  command_brakes_on_ = brakes_on;
  return Exchange(Pa10MessageType::kMotionCommand, MotionCommandData(command));
}

void Pa10ArcnetArm::UpdateState(const MotionReply& reply, bool brakes_on) {
  ArmState s;
  s.servo_on = true;
  s.brakes_released = !brakes_on;
  for (int j = 0; j < kPa10Joints; ++j) {
    const ServoReplyWords& a = reply.axes[j];
    s.angles_rad[j] = CountsToAngle(a.angle);
    s.speeds_rad_s[j] = CountsToSpeed(a.speed);
    s.torques_nm[j] = CountsToTorque(j, a.torque);
    s.servo_status[j] = a.status;
    s.servo_on = s.servo_on && !(a.status & servo_status::kPowerOff);
    const std::string joint = "joint " + std::to_string(j + 1) + ": ";
    if (const uint16_t code = AlarmCode(a.status); code != 0) {
      s.alarm = true;
      s.alarm_text = Join(s.alarm_text, joint + "alarm " + DescribeServoAlarm(code));
    }
    if (a.status & servo_status::kPositiveAngleLimit)
      s.warning_text = Join(s.warning_text, joint + "at the positive angle limit");
    if (a.status & servo_status::kNegativeAngleLimit)
      s.warning_text = Join(s.warning_text, joint + "at the negative angle limit");
  }
  s.arm_status = reply.arm_status;
  if (const uint16_t code = AlarmCode(reply.arm_status); code != 0) {
    s.alarm = true;
    s.alarm_text = Join(s.alarm_text, "controller: alarm " + DescribeArmAlarm(code));
  }
  if (reply.arm_status & arm_status::kPowerTemperatureWarning)
    s.warning_text = Join(s.warning_text, "controller: power supply temperature warning");
  last_state_ = s;
}

std::optional<Pa10ArcnetArm::Failure> Pa10ArcnetArm::ReadFresh() {
  std::optional<Failure> failure = Exchange(Pa10MessageType::kStartControl, {});
  if (!failure) failure = SendCommand({}, /*brakes_on=*/true);
  const std::optional<Failure> end = Exchange(Pa10MessageType::kStopControl, {});
  return failure ? failure : end;
}

void Pa10ArcnetArm::Start() {
  if (const auto failure = ReadFresh()) throw ArmError(Describe() + ": " + failure->message);
  if (last_state_.alarm) {
    throw ArmError(Describe() + ": alarm: " + last_state_.alarm_text +
                   " (clear it after removing the cause: `photomodel arm clear-alarm`)");
  }
  started_ = true;
}

void Pa10ArcnetArm::Stop() {
  started_ = false;
  if (!in_control_) return;
  SendCommand({}, /*brakes_on=*/true);  // best effort: a silent controller is already stopping
  Exchange(Pa10MessageType::kStopControl, {});
}

void Pa10ArcnetArm::ClearAlarm() {
  for (uint16_t axis = 1; axis <= kPa10Joints; ++axis) {
    if (const auto failure = Exchange(Pa10MessageType::kClearAlarm, ClearAlarmData(axis))) {
      throw ArmError(Describe() + ": " + failure->message);
    }
  }
  if (const auto failure = ReadFresh()) throw ArmError(Describe() + ": " + failure->message);
}

ArmState Pa10ArcnetArm::State() {
  if (in_control_) return last_state_;
  if (const auto failure = ReadFresh()) throw ArmError(Describe() + ": " + failure->message);
  return last_state_;
}

std::string Pa10ArcnetArm::CheckReported() const {
  const ArmState& s = last_state_;
  for (int j = 0; j < kPa10Joints; ++j) {
    char text[200];
    if (s.angles_rad[j] < config_.MinRad(j) - options_.angle_margin_rad ||
        s.angles_rad[j] > config_.MaxRad(j) + options_.angle_margin_rad) {
      std::snprintf(text, sizeof(text), "joint %d reported at %.3f deg, outside [%.1f, %.1f] deg",
                    j + 1, RadToDeg(s.angles_rad[j]), config_.limits[j].min_deg,
                    config_.limits[j].max_deg);
      return text;
    }
    if (std::abs(s.speeds_rad_s[j]) > config_.MaxSpeedRadS(j) * options_.speed_margin) {
      std::snprintf(text, sizeof(text),
                    "joint %d reported at %.2f deg/s, above its limit %.1f deg/s", j + 1,
                    RadToDeg(s.speeds_rad_s[j]), config_.limits[j].max_speed_deg_s);
      return text;
    }
  }
  return "";
}

void Pa10ArcnetArm::Abort(const Failure& failure, MoveResult* result) {
  const ArmState before = last_state_;
  bool answered = false;
  if (in_control_) {
    answered = !SendCommand({}, /*brakes_on=*/true);
    Exchange(Pa10MessageType::kStopControl, {});
  }
  result->outcome = failure.outcome;
  result->message = failure.message;
  // The braking command's answer may name what the controller saw (e.g. its watchdog).
  if (answered && last_state_.alarm &&
      failure.message.find(last_state_.alarm_text) == std::string::npos)
    result->message += "; controller reports: " + last_state_.alarm_text;
  result->final_state = answered ? last_state_ : before;
}

MoveResult Pa10ArcnetArm::MoveTo(const JointVector& target, double speed_fraction) {
  MoveResult result;
  const int64_t start_us = clock_->NowUs();
  auto finish = [&]() {
    result.duration_s = (clock_->NowUs() - start_us) * 1e-6;
    return result;
  };
  auto fail = [&](const Failure& failure) {
    Abort(failure, &result);
    return finish();
  };
  if (const std::string why = CheckTarget(config_, target, speed_fraction); !why.empty()) {
    result.outcome = MoveOutcome::kRejected;
    result.message = why;
    result.final_state = last_state_;
    return finish();
  }
  if (!started_) {
    result.outcome = MoveOutcome::kRejected;
    result.message = "arm not started";
    result.final_state = last_state_;
    return finish();
  }

  // S, (T), one braked command: where the arm is, and whether it is free of alarms.
  if (auto f = Exchange(Pa10MessageType::kStartControl, {})) return fail(*f);
  if (options_.send_start_brake_release) {
    if (auto f = Exchange(Pa10MessageType::kStartBrakeRelease, {})) return fail(*f);
  }
  if (auto f = SendCommand({}, /*brakes_on=*/true)) return fail(*f);
  result.cycles = 1;
  if (last_state_.alarm) {
    return fail({MoveOutcome::kRejected, "alarm active: " + last_state_.alarm_text});
  }

  const JointTrajectory trajectory(config_, last_state_.angles_rad, target, speed_fraction);
  const double cycle_s = options_.cycle_us * 1e-6;
  const int64_t t0_us = clock_->NowUs();
  int64_t next_us = t0_us;
  JointVector commanded{};  // speeds of the last command
  int64_t commanded_us = t0_us;
  for (int k = 1;; ++k) {
    next_us = std::max(next_us + options_.cycle_us, clock_->NowUs());
    clock_->SleepUntilUs(next_us);
    const int64_t now = clock_->NowUs();
    if (last_reply_us_ && now - *last_reply_us_ > options_.watchdog_us) {
      char text[200];
      std::snprintf(text, sizeof(text),
                    "cycle %d came %.1f ms after the controller's last reply, beyond its %.1f ms "
                    "watchdog: the controller stops the arm",
                    k, (now - *last_reply_us_) * 1e-3, options_.watchdog_us * 1e-3);
      return fail({MoveOutcome::kCommTimeout, text});
    }
    // Where the arm is now: the last reported angle moved on at the speed then commanded.
    const double t = (now - t0_us) * 1e-6;
    JointVector predicted, speeds;
    bool arrived = t >= trajectory.DurationS();
    const JointVector here = trajectory.Angles(t), ahead = trajectory.Angles(t + cycle_s);
    for (int j = 0; j < kPa10Joints; ++j) {
      predicted[j] = last_state_.angles_rad[j] + commanded[j] * (now - commanded_us) * 1e-6;
      arrived = arrived && std::abs(target[j] - predicted[j]) <= options_.arrival_tolerance_rad;
      const double v =
          (ahead[j] - here[j]) / cycle_s + options_.position_gain_per_s * (here[j] - predicted[j]);
      speeds[j] = std::clamp(v, -config_.MaxSpeedRadS(j), config_.MaxSpeedRadS(j));
    }
    if (arrived) break;
    if (t > trajectory.DurationS() + options_.settle_cycles * cycle_s) {
      return fail({MoveOutcome::kProtocolError, "the arm did not arrive within " +
                                                    std::to_string(options_.settle_cycles) +
                                                    " cycles after the trajectory's end"});
    }
    if (auto f = SendCommand(speeds, /*brakes_on=*/false)) return fail(*f);
    commanded = speeds;
    commanded_us = now;
    result.cycles += 1;
    if (last_state_.alarm) return fail({MoveOutcome::kAlarm, last_state_.alarm_text});
    if (!last_state_.servo_on)
      return fail({MoveOutcome::kAlarm, "the controller switched a servo off"});
    if (const std::string breach = CheckReported(); !breach.empty())
      return fail({MoveOutcome::kLimitBreach, breach});
  }
  if (auto f = SendCommand({}, /*brakes_on=*/true)) return fail(*f);
  result.cycles += 1;
  const ArmState reached = last_state_;
  if (auto f = Exchange(Pa10MessageType::kStopControl, {})) return fail(*f);
  result.final_state = last_state_;
  for (int j = 0; j < kPa10Joints; ++j) {
    if (std::abs(reached.angles_rad[j] - target[j]) > options_.arrival_tolerance_rad) {
      char text[160];
      std::snprintf(text, sizeof(text), "joint %d stopped at %.4f deg, target %.4f deg", j + 1,
                    RadToDeg(reached.angles_rad[j]), RadToDeg(target[j]));
      result.outcome = MoveOutcome::kProtocolError;
      result.message = text;
      break;
    }
  }
  return finish();
}

}  // namespace photomodel
