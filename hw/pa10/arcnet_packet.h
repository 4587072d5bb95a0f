// The PA10 controller's ARCNET messages, laid out as the public MhiPa10Arcnet driver (Orca
// robotics, hydro libraries; hw/README.md names it and lists what it leaves open) exchanges them
// through the Linux arcnet driver's raw mode. A frame is a 6-byte header and the message's data:
//
//   byte 0  sender node          byte 3  constant 0xb7 (the driver writes it; meaning unknown)
//   byte 1  receiver node        byte 4  frame number, 0x00..0x7f, wraps after 0x7f
//   byte 2  data pointer         byte 5  message type, an ASCII letter (S, T, C, E, A)
//   bytes 6.. data, big-endian words
//
// Bytes 0-3 are the ARCNET hardware header: the data pointer is where byte 4 lands in the
// controller's 256-byte packet page, 256 - (data bytes + 2): 254 without data, 252 for a clear
// alarm, 210 for a motion command.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "hw/pa10/pa10_config.h"

namespace photomodel {

using ArcnetFrame = std::vector<uint8_t>;

constexpr size_t kArcnetPageBytes = 256;
constexpr size_t kPa10HeaderBytes = 6;
constexpr uint8_t kPa10HeaderConstant = 0xb7;
constexpr uint8_t kPa10LastFrameNumber = 0x7f;
// The driver's default node ids (its message factory's defaults, used by all its messages).
constexpr uint8_t kPa10HostNode = 0xff;
constexpr uint8_t kPa10ControllerNode = 0xfe;

enum class Pa10MessageType : uint8_t {
  kStartControl = 'S',
  kStartBrakeRelease = 'T',
  kMotionCommand = 'C',
  kStopControl = 'E',
  kClearAlarm = 'A',
};
std::string ToString(Pa10MessageType type);
bool IsPa10MessageType(uint8_t byte);

// 0x00, 0x01, ..., 0x7f, 0x00, ...
uint8_t NextFrameNumber(uint8_t frame_number);
// 256 - (data bytes + 2).
uint8_t DataPointerFor(size_t data_bytes);

// Motion command ('C'), per axis: a status word, a torque word, a speed word; then one word for
// the communication CPU. The controller is driven in joint velocity (or torque), not position.
namespace servo_command {
constexpr uint16_t kBrakeOn = 0x0001;
constexpr uint16_t kServoPowerOn = 0x0002;
constexpr uint16_t kTorqueCommand = 0x0004;         // the value is a torque, else a speed
constexpr uint16_t kStopOnOtherAxisAlarm = 0x0010;  // an alarm on any axis stops this one too
}  // namespace servo_command
namespace comm_command {
constexpr uint16_t kWatchDeadmanSwitch = 0x0008;
}  // namespace comm_command

struct ServoCommandWords {
  uint16_t status = 0;
  int16_t torque = 0;
  int16_t speed = 0;
  bool operator==(const ServoCommandWords&) const = default;
};
struct MotionCommand {
  std::array<ServoCommandWords, kPa10Joints> axes{};
  uint16_t comm_cpu = 0;
  bool operator==(const MotionCommand&) const = default;
};
constexpr size_t kMotionCommandDataBytes = kPa10Joints * 6 + 2;  // 44

// The controller's answer to a motion command, per axis: status, angle, speed, torque; then the
// arm (communication CPU) status word. Status bits and alarm codes: pa10_status.h.
struct ServoReplyWords {
  uint16_t status = 0;
  int32_t angle = 0;
  int16_t speed = 0;
  int16_t torque = 0;
  bool operator==(const ServoReplyWords&) const = default;
};
struct MotionReply {
  std::array<ServoReplyWords, kPa10Joints> axes{};
  uint16_t arm_status = 0;
  bool operator==(const MotionReply&) const = default;
};
constexpr size_t kMotionReplyDataBytes = kPa10Joints * 10 + 2;  // 72

constexpr size_t kClearAlarmDataBytes = 2;  // u16 axis number

// Units of the words. Angle: 0.439453125e-3 deg per count (s32). Speed: 5000 counts per rad/s
// (s16, so at most 6.55 rad/s). Torque: 4096 counts = the axis's rated motor torque (s16), the
// ratings below, so one count is a different torque on every axis. Conversions to words round
// and saturate at the word's range.
constexpr double kAngleDegPerCount = 0.439453125e-3;
constexpr double kSpeedCountsPerRadS = 5000.0;
constexpr double kTorqueCountsPerRated = 4096.0;
constexpr std::array<double, kPa10Joints> kRatedMotorTorqueNm = {4.64, 4.64, 2.0, 2.0,
                                                                 0.29, 0.29, 0.29};
int32_t AngleToCounts(double rad);
double CountsToAngle(int32_t counts);
int16_t SpeedToCounts(double rad_s);
double CountsToSpeed(int16_t counts);
int16_t TorqueToCounts(int axis, double motor_nm);
double CountsToTorque(int axis, int16_t counts);

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Pa10Frame {
  uint8_t sender = 0;
  uint8_t receiver = 0;
  uint8_t frame_number = 0;
  uint8_t type = 0;  // a Pa10MessageType when valid
  std::vector<uint8_t> data;
  bool operator==(const Pa10Frame&) const = default;
};

// Header + data; the data pointer and the constant byte are derived.
ArcnetFrame EncodeFrame(const Pa10Frame& frame);
// Throws ProtocolError for a frame shorter than the header, longer than a page, or whose data
// pointer does not match its length. Does not check the type or the data length.
Pa10Frame DecodeFrame(const uint8_t* bytes, size_t size);
inline Pa10Frame DecodeFrame(const ArcnetFrame& bytes) {
  return DecodeFrame(bytes.data(), bytes.size());
}

// Message bodies. Decoders throw ProtocolError for the wrong type or data length (a reply's
// type byte is not checked).
std::vector<uint8_t> MotionCommandData(const MotionCommand& command);
MotionCommand DecodeMotionCommand(const Pa10Frame& frame);
std::vector<uint8_t> MotionReplyData(const MotionReply& reply);
MotionReply DecodeMotionReply(const Pa10Frame& frame);
std::vector<uint8_t> ClearAlarmData(uint16_t axis_number);
uint16_t DecodeClearAlarm(const Pa10Frame& frame);

}  // namespace photomodel
