#include "hw/pa10/arcnet_packet.h"

#include <cmath>
#include <cstdio>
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

void Put16(std::vector<uint8_t>* out, uint16_t v) {
  out->push_back(static_cast<uint8_t>(v >> 8));
  out->push_back(static_cast<uint8_t>(v));
}
void Put32(std::vector<uint8_t>* out, uint32_t v) {
  Put16(out, static_cast<uint16_t>(v >> 16));
  Put16(out, static_cast<uint16_t>(v));
}
uint16_t Get16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }
uint32_t Get32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

std::string TypeText(uint8_t type) {
  if (IsPa10MessageType(type)) return ToString(static_cast<Pa10MessageType>(type));
  char text[32];
  std::snprintf(text, sizeof(text), "type byte 0x%02x", type);
  return text;
}

void Expect(const Pa10Frame& frame, Pa10MessageType type, size_t data_bytes,
            bool check_type = true) {
  if (check_type && frame.type != static_cast<uint8_t>(type)) {
    throw ProtocolError("expected a " + ToString(type) + " message, got " + TypeText(frame.type));
  }
  if (frame.data.size() != data_bytes) {
    throw ProtocolError(ToString(type) + (check_type ? "" : " reply") + " with " +
                        std::to_string(frame.data.size()) + " data bytes, expected " +
                        std::to_string(data_bytes));
  }
}

}  // namespace

std::string ToString(Pa10MessageType type) {
  switch (type) {
    case Pa10MessageType::kStartControl:
      return "start control ('S')";
    case Pa10MessageType::kStartBrakeRelease:
      return "start brake release ('T')";
    case Pa10MessageType::kMotionCommand:
      return "motion command ('C')";
    case Pa10MessageType::kStopControl:
      return "stop control ('E')";
    case Pa10MessageType::kClearAlarm:
      return "clear alarm ('A')";
  }
  return "?";
}

bool IsPa10MessageType(uint8_t byte) {
  return byte == 'S' || byte == 'T' || byte == 'C' || byte == 'E' || byte == 'A';
}

uint8_t NextFrameNumber(uint8_t frame_number) {
  return frame_number >= kPa10LastFrameNumber ? 0 : static_cast<uint8_t>(frame_number + 1);
}

uint8_t DataPointerFor(size_t data_bytes) {
  if (data_bytes + kPa10HeaderBytes > kArcnetPageBytes) {
    throw ProtocolError(std::to_string(data_bytes) + " data bytes do not fit an ARCNET page");
  }
  return static_cast<uint8_t>(kArcnetPageBytes - (data_bytes + 2));
}

int32_t AngleToCounts(double rad) { return Saturate<int32_t>(RadToDeg(rad) / kAngleDegPerCount); }
double CountsToAngle(int32_t counts) { return DegToRad(counts * kAngleDegPerCount); }
int16_t SpeedToCounts(double rad_s) { return Saturate<int16_t>(rad_s * kSpeedCountsPerRadS); }
double CountsToSpeed(int16_t counts) { return counts / kSpeedCountsPerRadS; }
int16_t TorqueToCounts(int axis, double motor_nm) {
  return Saturate<int16_t>(motor_nm / kRatedMotorTorqueNm.at(axis) * kTorqueCountsPerRated);
}
double CountsToTorque(int axis, int16_t counts) {
  return counts / kTorqueCountsPerRated * kRatedMotorTorqueNm.at(axis);
}

ArcnetFrame EncodeFrame(const Pa10Frame& frame) {
  ArcnetFrame bytes;
  bytes.reserve(kPa10HeaderBytes + frame.data.size());
  bytes.push_back(frame.sender);
  bytes.push_back(frame.receiver);
  bytes.push_back(DataPointerFor(frame.data.size()));
  bytes.push_back(kPa10HeaderConstant);
  bytes.push_back(frame.frame_number);
  bytes.push_back(frame.type);
  bytes.insert(bytes.end(), frame.data.begin(), frame.data.end());
  return bytes;
}

Pa10Frame DecodeFrame(const uint8_t* bytes, size_t size) {
  if (size < kPa10HeaderBytes || size > kArcnetPageBytes) {
    throw ProtocolError("PA10 frame of " + std::to_string(size) + " bytes, expected " +
                        std::to_string(kPa10HeaderBytes) + " to " +
                        std::to_string(kArcnetPageBytes));
  }
  const size_t data_bytes = size - kPa10HeaderBytes;
  if (bytes[2] != DataPointerFor(data_bytes)) {
    throw ProtocolError("PA10 frame with data pointer " + std::to_string(bytes[2]) + " and " +
                        std::to_string(data_bytes) + " data bytes, expected data pointer " +
                        std::to_string(DataPointerFor(data_bytes)));
  }
  Pa10Frame frame;
  frame.sender = bytes[0];
  frame.receiver = bytes[1];
  frame.frame_number = bytes[4];
  frame.type = bytes[5];
  frame.data.assign(bytes + kPa10HeaderBytes, bytes + size);
  return frame;
}

std::vector<uint8_t> MotionCommandData(const MotionCommand& command) {
  std::vector<uint8_t> data;
  data.reserve(kMotionCommandDataBytes);
  for (const ServoCommandWords& a : command.axes) {
    Put16(&data, a.status);
    Put16(&data, static_cast<uint16_t>(a.torque));
    Put16(&data, static_cast<uint16_t>(a.speed));
  }
  Put16(&data, command.comm_cpu);
  return data;
}

MotionCommand DecodeMotionCommand(const Pa10Frame& frame) {
  Expect(frame, Pa10MessageType::kMotionCommand, kMotionCommandDataBytes);
  MotionCommand command;
  const uint8_t* p = frame.data.data();
  for (ServoCommandWords& a : command.axes) {
    a.status = Get16(p);
    a.torque = static_cast<int16_t>(Get16(p + 2));
    a.speed = static_cast<int16_t>(Get16(p + 4));
    p += 6;
  }
  command.comm_cpu = Get16(p);
  return command;
}

std::vector<uint8_t> MotionReplyData(const MotionReply& reply) {
  std::vector<uint8_t> data;
  data.reserve(kMotionReplyDataBytes);
  for (const ServoReplyWords& a : reply.axes) {
    Put16(&data, a.status);
    Put32(&data, static_cast<uint32_t>(a.angle));
    Put16(&data, static_cast<uint16_t>(a.speed));
    Put16(&data, static_cast<uint16_t>(a.torque));
  }
  Put16(&data, reply.arm_status);
  return data;
}

MotionReply DecodeMotionReply(const Pa10Frame& frame) {
  // The public driver never looks at a reply's type byte: neither do we.
  Expect(frame, Pa10MessageType::kMotionCommand, kMotionReplyDataBytes, /*check_type=*/false);
  MotionReply reply;
  const uint8_t* p = frame.data.data();
  for (ServoReplyWords& a : reply.axes) {
    a.status = Get16(p);
    a.angle = static_cast<int32_t>(Get32(p + 2));
    a.speed = static_cast<int16_t>(Get16(p + 6));
    a.torque = static_cast<int16_t>(Get16(p + 8));
    p += 10;
  }
  reply.arm_status = Get16(p);
  return reply;
}

std::vector<uint8_t> ClearAlarmData(uint16_t axis_number) {
  std::vector<uint8_t> data;
  Put16(&data, axis_number);
  return data;
}

uint16_t DecodeClearAlarm(const Pa10Frame& frame) {
  Expect(frame, Pa10MessageType::kClearAlarm, kClearAlarmDataBytes);
  return Get16(frame.data.data());
}

}  // namespace photomodel
