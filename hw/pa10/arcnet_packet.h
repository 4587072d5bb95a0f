// The PA10 controller's ARCNET packets: fixed 256 bytes, big-endian words. The field set (sender,
// receiver, data pointer, frame counter, message type; per-axis status, angle, speed and torque)
// follows public descriptions of the MHI controller's protocol; the byte offsets, word widths,
// type codes, status bits and units below are OUR ASSUMPTIONS (hw/README.md lists them), kept
// in this one file so a lab can correct them against the controller's manual.
//
//   byte 0        sender node id
//   byte 1        receiver node id
//   byte 2        data pointer: offset of the data block = 256 - data length (ARCNET short packet)
//   bytes 3..dp-1 zero
//   data block:   u16 frame counter, u8 message type, u8 axis count (7),
//                 7 x {u16 status, s32 angle, s32 speed, s16 torque}   (12 bytes per axis)
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "hw/pa10/pa10_config.h"

namespace photomodel {

constexpr size_t kArcnetPacketBytes = 256;
using ArcnetBytes = std::array<uint8_t, kArcnetPacketBytes>;

enum class Pa10MessageType : uint8_t {
  kStartControl = 0x01,  // servo on
  kBrakeRelease = 0x02,
  kMotionCommand = 0x03,  // per-axis target angle and speed, once per 2 ms cycle
  kStop = 0x04,           // zero speed, brakes on, servo off
  kClearAlarm = 0x05,
  kStatusRequest = 0x06,
  kReplyFlag = 0x80,  // a controller reply carries the request's type | 0x80
};
std::string ToString(Pa10MessageType type);

// Per-axis status word bits (assumed).
namespace axis_status {
constexpr uint16_t kServoOn = 1 << 0;
constexpr uint16_t kBrakeReleased = 1 << 1;
constexpr uint16_t kAlarm = 1 << 2;
constexpr uint16_t kJointLimit = 1 << 3;
constexpr uint16_t kSpeedLimit = 1 << 4;
constexpr uint16_t kWatchdog = 1 << 5;
constexpr uint16_t kAlarmCodeShift = 8;  // bits 8..15: controller alarm code (0 = none)
}  // namespace axis_status

// Units of the words (assumed): angle 1e-6 rad, speed 1e-6 rad/s, torque 0.01 N m.
constexpr double kAngleRadPerLsb = 1e-6;
constexpr double kSpeedRadSPerLsb = 1e-6;
constexpr double kTorqueNmPerLsb = 0.01;
int32_t AngleToWord(double rad);
double WordToAngle(int32_t word);
int32_t SpeedToWord(double rad_s);
double WordToSpeed(int32_t word);
int16_t TorqueToWord(double nm);
double WordToTorque(int16_t word);

struct AxisWords {
  uint16_t status = 0;
  int32_t angle = 0;
  int32_t speed = 0;
  int16_t torque = 0;
  bool operator==(const AxisWords&) const = default;
};

struct ArcnetPacket {
  uint8_t sender = 0;
  uint8_t receiver = 0;
  uint16_t frame_counter = 0;
  uint8_t type = 0;  // a Pa10MessageType, possibly | kReplyFlag
  std::array<AxisWords, kPa10Joints> axes{};
  bool operator==(const ArcnetPacket&) const = default;
};

// The data block's length and so the data pointer value.
constexpr size_t kArcnetDataBytes = 4 + kPa10Joints * 12;
constexpr uint8_t kArcnetDataPointer = static_cast<uint8_t>(kArcnetPacketBytes - kArcnetDataBytes);

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

ArcnetBytes EncodePacket(const ArcnetPacket& packet);
// Throws ProtocolError for a wrong size, data pointer or axis count.
ArcnetPacket DecodePacket(const uint8_t* bytes, size_t size);

}  // namespace photomodel
