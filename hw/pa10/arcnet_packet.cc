#include "hw/pa10/arcnet_packet.h"

#include <cmath>
#include <limits>

namespace photomodel {
namespace {

template <typename Int>
Int Saturate(double value) {
  const double r = std::round(value);
  if (!(r > static_cast<double>(std::numeric_limits<Int>::min())))
    return std::numeric_limits<Int>::min();
  if (!(r < static_cast<double>(std::numeric_limits<Int>::max())))
    return std::numeric_limits<Int>::max();
  return static_cast<Int>(r);
}

void Put16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v >> 8);
  p[1] = static_cast<uint8_t>(v);
}
void Put32(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v >> 24);
  p[1] = static_cast<uint8_t>(v >> 16);
  p[2] = static_cast<uint8_t>(v >> 8);
  p[3] = static_cast<uint8_t>(v);
}
uint16_t Get16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }
uint32_t Get32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

}  // namespace

std::string ToString(Pa10MessageType type) {
  const auto code = static_cast<uint8_t>(type);
  const std::string reply = (code & 0x80) ? " reply" : "";
  switch (static_cast<Pa10MessageType>(code & 0x7f)) {
    case Pa10MessageType::kStartControl:
      return "start control" + reply;
    case Pa10MessageType::kBrakeRelease:
      return "brake release" + reply;
    case Pa10MessageType::kMotionCommand:
      return "motion command" + reply;
    case Pa10MessageType::kStop:
      return "stop" + reply;
    case Pa10MessageType::kClearAlarm:
      return "clear alarm" + reply;
    case Pa10MessageType::kStatusRequest:
      return "status request" + reply;
    default:
      return "type 0x" + std::to_string(code);
  }
}

int32_t AngleToWord(double rad) { return Saturate<int32_t>(rad / kAngleRadPerLsb); }
double WordToAngle(int32_t word) { return word * kAngleRadPerLsb; }
int32_t SpeedToWord(double rad_s) { return Saturate<int32_t>(rad_s / kSpeedRadSPerLsb); }
double WordToSpeed(int32_t word) { return word * kSpeedRadSPerLsb; }
int16_t TorqueToWord(double nm) { return Saturate<int16_t>(nm / kTorqueNmPerLsb); }
double WordToTorque(int16_t word) { return word * kTorqueNmPerLsb; }

ArcnetBytes EncodePacket(const ArcnetPacket& packet) {
  ArcnetBytes b{};
  b[0] = packet.sender;
  b[1] = packet.receiver;
  b[2] = kArcnetDataPointer;
  uint8_t* d = b.data() + kArcnetDataPointer;
  Put16(d, packet.frame_counter);
  d[2] = packet.type;
  d[3] = kPa10Joints;
  d += 4;
  for (const AxisWords& a : packet.axes) {
    Put16(d, a.status);
    Put32(d + 2, static_cast<uint32_t>(a.angle));
    Put32(d + 6, static_cast<uint32_t>(a.speed));
    Put16(d + 10, static_cast<uint16_t>(a.torque));
    d += 12;
  }
  return b;
}

ArcnetPacket DecodePacket(const uint8_t* bytes, size_t size) {
  if (size != kArcnetPacketBytes) {
    throw ProtocolError("ARCNET packet of " + std::to_string(size) + " bytes, expected 256");
  }
  if (bytes[2] != kArcnetDataPointer) {
    throw ProtocolError("ARCNET data pointer " + std::to_string(bytes[2]) + ", expected " +
                        std::to_string(kArcnetDataPointer));
  }
  const uint8_t* d = bytes + kArcnetDataPointer;
  if (d[3] != kPa10Joints) {
    throw ProtocolError("PA10 packet for " + std::to_string(d[3]) + " axes, expected 7");
  }
  ArcnetPacket p;
  p.sender = bytes[0];
  p.receiver = bytes[1];
  p.frame_counter = Get16(d);
  p.type = d[2];
  d += 4;
  for (AxisWords& a : p.axes) {
    a.status = Get16(d);
    a.angle = static_cast<int32_t>(Get32(d + 2));
    a.speed = static_cast<int32_t>(Get32(d + 6));
    a.torque = static_cast<int16_t>(Get16(d + 10));
    d += 12;
  }
  return p;
}

}  // namespace photomodel
