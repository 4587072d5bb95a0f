// Golden frames of the PA10 ARCNET protocol, written out byte by byte from the protocol facts
// (hw/README.md): each is decoded into its fields and the fields encoded back to the same bytes.
#include "hw/pa10/arcnet_packet.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hw/pa10/pa10_status.h"
#include "hw/pa10/transport.h"

namespace photomodel {
namespace {

// clang-format off
// Header: sender, receiver, data pointer, 0xb7, frame number, type letter.
const ArcnetFrame kStartControl = {0xFF, 0xFE, 0xFE, 0xB7, 0x01, 'S'};
const ArcnetFrame kStartBrakeRelease = {0xFF, 0xFE, 0xFE, 0xB7, 0x02, 'T'};
const ArcnetFrame kStopControl = {0xFF, 0xFE, 0xFE, 0xB7, 0x7F, 'E'};
// Clear alarm of axis 3: data pointer 256 - (2 + 2) = 252 = 0xFC.
const ArcnetFrame kClearAlarmAxis3 = {0xFF, 0xFE, 0xFC, 0xB7, 0x05, 'A', 0x00, 0x03};

// Motion command, data pointer 256 - (44 + 2) = 210 = 0xD2. Per axis status, torque, speed.
const ArcnetFrame kMotionCommand = {
    0xFF, 0xFE, 0xD2, 0xB7, 0x10, 'C',
    0x00, 0x02, 0x09, 0xC4, 0x09, 0xC4,  // S1: servo on, brake off, +0.5 rad/s = 2500 counts
    0x00, 0x03, 0x00, 0x00, 0x00, 0x00,  // S2: servo on, brake on
    0x00, 0x02, 0xFE, 0x0C, 0xFE, 0x0C,  // S3: -0.1 rad/s = -500 counts
    0x00, 0x03, 0x00, 0x00, 0x00, 0x00,  // E1
    0x00, 0x03, 0x00, 0x00, 0x00, 0x00,  // E2
    0x00, 0x03, 0x00, 0x00, 0x00, 0x00,  // W1
    0x00, 0x13, 0x00, 0x00, 0x00, 0x00,  // W2: also "stop on another axis's alarm"
    0x00, 0x08,                          // communication CPU: watch the dead-man switch
};

// Its reply: data pointer 256 - (72 + 2) = 182 = 0xB6. Per axis status, angle, speed, torque;
// then the arm status.
const ArcnetFrame kMotionReply = {
    0xFE, 0xFF, 0xB6, 0xB7, 0x10, 'C',
    0x00, 0x00, 0x00, 0x03, 0x20, 0x00, 0x09, 0xC4, 0x10, 0x00,  // S1: 90 deg, 0.5 rad/s, 4096
    0xC0, 0x00, 0xFF, 0xFE, 0x70, 0x00, 0x00, 0x00, 0xF8, 0x00,  // S2: power off, uncontrollable,
                                                                 //     -45 deg, torque -2048
    0x00, 0x91, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // S3: + limit, alarm 0x0090
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // E1
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x10, 0x00,  // E2: torque 4096
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // W1
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // W2
    0x00, 0x54,  // arm: 100 V output on (0x0004), alarm 0x0050 (host timed out)
};
// clang-format on

Pa10Frame Frame(uint8_t sender, uint8_t receiver, uint8_t number, Pa10MessageType type,
                std::vector<uint8_t> data = {}) {
  return Pa10Frame{sender, receiver, number, static_cast<uint8_t>(type), std::move(data)};
}

TEST(ArcnetPacketTest, BareCommandsBothWays) {
  const Pa10Frame s = Frame(0xFF, 0xFE, 0x01, Pa10MessageType::kStartControl);
  EXPECT_EQ(EncodeFrame(s), kStartControl);
  EXPECT_EQ(DecodeFrame(kStartControl), s);
  const Pa10Frame t = Frame(0xFF, 0xFE, 0x02, Pa10MessageType::kStartBrakeRelease);
  EXPECT_EQ(EncodeFrame(t), kStartBrakeRelease);
  EXPECT_EQ(DecodeFrame(kStartBrakeRelease), t);
  const Pa10Frame e = Frame(0xFF, 0xFE, 0x7F, Pa10MessageType::kStopControl);
  EXPECT_EQ(EncodeFrame(e), kStopControl);
  EXPECT_EQ(DecodeFrame(kStopControl), e);
}

TEST(ArcnetPacketTest, ClearAlarmBothWays) {
  const Pa10Frame a = Frame(0xFF, 0xFE, 0x05, Pa10MessageType::kClearAlarm, ClearAlarmData(3));
  EXPECT_EQ(EncodeFrame(a), kClearAlarmAxis3);
  EXPECT_EQ(DecodeClearAlarm(DecodeFrame(kClearAlarmAxis3)), 3);
}

TEST(ArcnetPacketTest, MotionCommandBothWays) {
  MotionCommand c;
  for (ServoCommandWords& a : c.axes)
    a.status = servo_command::kServoPowerOn | servo_command::kBrakeOn;
  c.axes[0] = {servo_command::kServoPowerOn, SpeedToCounts(0.5), SpeedToCounts(0.5)};
  c.axes[2] = {servo_command::kServoPowerOn, SpeedToCounts(-0.1), SpeedToCounts(-0.1)};
  c.axes[6].status |= servo_command::kStopOnOtherAxisAlarm;
  c.comm_cpu = comm_command::kWatchDeadmanSwitch;
  const Pa10Frame frame =
      Frame(0xFF, 0xFE, 0x10, Pa10MessageType::kMotionCommand, MotionCommandData(c));
  EXPECT_EQ(EncodeFrame(frame), kMotionCommand);
  const MotionCommand decoded = DecodeMotionCommand(DecodeFrame(kMotionCommand));
  EXPECT_EQ(decoded, c);
  EXPECT_EQ(decoded.axes[0].speed, 2500);
  EXPECT_EQ(decoded.axes[2].speed, -500);
  EXPECT_EQ(kMotionCommand.size(), 6u + kMotionCommandDataBytes);
}

TEST(ArcnetPacketTest, MotionReplyBothWaysWithUnits) {
  const Pa10Frame frame = DecodeFrame(kMotionReply);
  EXPECT_EQ(frame.sender, 0xFE);
  EXPECT_EQ(frame.receiver, 0xFF);
  EXPECT_EQ(frame.frame_number, 0x10);
  const MotionReply r = DecodeMotionReply(frame);
  EXPECT_EQ(r.axes[0].angle, 204800);
  EXPECT_NEAR(CountsToAngle(r.axes[0].angle), M_PI / 2, 1e-12);  // 204800 x 0.439453125e-3 deg
  EXPECT_NEAR(CountsToSpeed(r.axes[0].speed), 0.5, 1e-12);
  EXPECT_NEAR(CountsToTorque(0, r.axes[0].torque), 4.64, 1e-12);  // 4096 counts = rated torque
  EXPECT_NEAR(CountsToAngle(r.axes[1].angle), -M_PI / 4, 1e-12);
  EXPECT_NEAR(CountsToTorque(1, r.axes[1].torque), -2.32, 1e-12);
  EXPECT_NEAR(CountsToTorque(4, r.axes[4].torque), 0.29, 1e-12);  // same count, smaller motor
  EXPECT_EQ(r.axes[1].status, servo_status::kPowerOff | servo_status::kUncontrollable);
  EXPECT_EQ(AlarmCode(r.axes[2].status), 0x0090);
  EXPECT_EQ(AlarmCode(r.arm_status), arm_alarm::kHostTimeout);
  Pa10Frame back = frame;
  back.data = MotionReplyData(r);
  EXPECT_EQ(EncodeFrame(back), kMotionReply);
}

TEST(ArcnetPacketTest, FrameNumbersWrapAfter0x7fAndDataPointersFollowTheLength) {
  EXPECT_EQ(NextFrameNumber(0x00), 0x01);
  EXPECT_EQ(NextFrameNumber(0x7e), 0x7f);
  EXPECT_EQ(NextFrameNumber(0x7f), 0x00);
  EXPECT_EQ(DataPointerFor(0), 254);
  EXPECT_EQ(DataPointerFor(kClearAlarmDataBytes), 252);
  EXPECT_EQ(DataPointerFor(kMotionCommandDataBytes), 210);
  EXPECT_EQ(DataPointerFor(kMotionReplyDataBytes), 182);
}

TEST(ArcnetPacketTest, UnitConversionsRoundAndSaturate) {
  EXPECT_EQ(AngleToCounts(DegToRad(0.439453125e-3)), 1);
  EXPECT_EQ(SpeedToCounts(1.0), 5000);
  EXPECT_EQ(SpeedToCounts(10.0), 32767);  // 6.55 rad/s is the word's limit
  EXPECT_EQ(SpeedToCounts(-10.0), -32768);
  EXPECT_EQ(TorqueToCounts(0, 4.64), 4096);
  EXPECT_EQ(TorqueToCounts(6, 0.29), 4096);
  EXPECT_EQ(TorqueToCounts(6, 4.64), 32767);  // a shoulder's torque does not fit a wrist's word
  EXPECT_NEAR(CountsToAngle(AngleToCounts(2.0)), 2.0, DegToRad(0.5 * kAngleDegPerCount));
}

TEST(ArcnetPacketTest, MalformedFramesAreProtocolErrors) {
  EXPECT_THROW(DecodeFrame(kStartControl.data(), 5), ProtocolError);  // shorter than a header
  ArcnetFrame wrong_pointer = kClearAlarmAxis3;
  wrong_pointer[2] = 0xFE;  // says "no data" but carries two bytes
  EXPECT_THROW(DecodeFrame(wrong_pointer), ProtocolError);
  EXPECT_THROW(DecodeFrame(ArcnetFrame(257, 0)), ProtocolError);
  EXPECT_THROW(DecodeMotionCommand(DecodeFrame(kClearAlarmAxis3)), ProtocolError);  // type 'A'
  EXPECT_THROW(DecodeMotionReply(DecodeFrame(kMotionCommand)), ProtocolError);      // 44 bytes
  EXPECT_THROW(DecodeClearAlarm(DecodeFrame(kStopControl)), ProtocolError);
}

TEST(Pa10StatusTest, TablesAndDescriptions) {
  EXPECT_EQ(ServoStatusBits().size(), 4u);
  EXPECT_EQ(ServoAlarmCodes().size(), 18u);
  EXPECT_EQ(ArmStatusBits().size(), 7u);
  EXPECT_EQ(ArmAlarmCodes().size(), 10u);
  for (const StatusEntry& e : ServoAlarmCodes()) EXPECT_EQ(AlarmCode(e.value), e.value);
  for (const StatusEntry& e : ArmAlarmCodes()) EXPECT_EQ(AlarmCode(e.value), e.value);
  for (const StatusEntry& e : ServoStatusBits()) EXPECT_EQ(AlarmCode(e.value), 0);
  for (const StatusEntry& e : ArmStatusBits()) EXPECT_EQ(AlarmCode(e.value), 0);
  EXPECT_EQ(DescribeServoAlarm(0x0FF0), "0x0FF0 communication timeout");
  EXPECT_EQ(DescribeServoAlarm(0x0140), "0x0140 (not in the table)");
  const std::vector<std::string> axis3 = DescribeServoStatus(0x0091);
  ASSERT_EQ(axis3.size(), 2u);
  EXPECT_EQ(axis3[0], "at the positive angle limit");
  EXPECT_EQ(axis3[1], "alarm 0x0090 motor torque fault");
  const std::vector<std::string> arm = DescribeArmStatus(0x0054);
  ASSERT_EQ(arm.size(), 2u);
  EXPECT_EQ(arm[0], "100 V power output on");
  EXPECT_EQ(arm[1], "alarm 0x0050 communication with the host timed out");
  EXPECT_NE(StatusTablesText().find("0x00F0  velocity limit exceeded"), std::string::npos);
}

TEST(SocketPairTransportTest, CarriesWholeFramesBothWays) {
  auto [a, b] = MakeSocketPairTransports();
  a->Send(kMotionCommand);
  ArcnetFrame received;
  ASSERT_TRUE(b->Receive(&received, 1000));
  EXPECT_EQ(received, kMotionCommand);
  EXPECT_FALSE(a->Receive(&received, 1));  // nothing pending: times out
  b->Send(kStartControl);
  ASSERT_TRUE(a->Receive(&received, 1000));
  EXPECT_EQ(received, kStartControl);
}

}  // namespace
}  // namespace photomodel
