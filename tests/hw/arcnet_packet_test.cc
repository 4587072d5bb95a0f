#include "hw/pa10/arcnet_packet.h"

#include <gtest/gtest.h>

#include "hw/pa10/transport.h"

namespace photomodel {
namespace {

ArcnetPacket Sample() {
  ArcnetPacket p;
  p.sender = 1;
  p.receiver = 2;
  p.frame_counter = 0xBEEF;
  p.type = static_cast<uint8_t>(Pa10MessageType::kMotionCommand);
  for (int j = 0; j < kPa10Joints; ++j) {
    p.axes[j] = {static_cast<uint16_t>(0x0100 * j + 3), AngleToWord(-1.5 + 0.5 * j),
                 SpeedToWord(0.25 * j - 0.5), TorqueToWord(-12.34 + j)};
  }
  return p;
}

TEST(ArcnetPacketTest, FixedSizeBigEndianLayout) {
  const ArcnetBytes b = EncodePacket(Sample());
  EXPECT_EQ(b.size(), 256u);
  EXPECT_EQ(b[0], 1);
  EXPECT_EQ(b[1], 2);
  EXPECT_EQ(b[2], 256 - 88);  // data pointer: 88 data bytes at the end of the page
  const size_t d = b[2];
  EXPECT_EQ(b[d], 0xBE);  // frame counter, big-endian
  EXPECT_EQ(b[d + 1], 0xEF);
  EXPECT_EQ(b[d + 2], 0x03);
  EXPECT_EQ(b[d + 3], 7);
  // Axis 0's angle -1.5 rad = -1500000 = 0xFFE91CA0, big-endian after its status word.
  EXPECT_EQ(b[d + 6], 0xFF);
  EXPECT_EQ(b[d + 7], 0xE9);
  EXPECT_EQ(b[d + 8], 0x1C);
  EXPECT_EQ(b[d + 9], 0xA0);
}

TEST(ArcnetPacketTest, RoundTripsAndConvertsUnits) {
  const ArcnetPacket p = Sample();
  const ArcnetBytes b = EncodePacket(p);
  EXPECT_EQ(DecodePacket(b.data(), b.size()), p);
  EXPECT_NEAR(WordToAngle(AngleToWord(2.0)), 2.0, 1e-6);
  EXPECT_NEAR(WordToSpeed(SpeedToWord(-3.1)), -3.1, 1e-6);
  EXPECT_NEAR(WordToTorque(TorqueToWord(12.345)), 12.35, 1e-9);
  EXPECT_EQ(TorqueToWord(1e9), 32767);  // saturates instead of wrapping
  EXPECT_EQ(TorqueToWord(-1e9), -32768);
}

TEST(ArcnetPacketTest, MalformedPacketsAreProtocolErrors) {
  ArcnetBytes b = EncodePacket(Sample());
  EXPECT_THROW(DecodePacket(b.data(), 255), ProtocolError);
  b[2] = 10;
  EXPECT_THROW(DecodePacket(b.data(), b.size()), ProtocolError);
  b = EncodePacket(Sample());
  b[b[2] + 3] = 6;
  EXPECT_THROW(DecodePacket(b.data(), b.size()), ProtocolError);
}

TEST(SocketPairTransportTest, CarriesWholePacketsBothWays) {
  auto [a, b] = MakeSocketPairTransports();
  const ArcnetBytes sent = EncodePacket(Sample());
  a->Send(sent);
  ArcnetBytes received{};
  ASSERT_TRUE(b->Receive(&received, 1000));
  EXPECT_EQ(received, sent);
  EXPECT_FALSE(a->Receive(&received, 1));  // nothing pending: times out
  b->Send(sent);
  ASSERT_TRUE(a->Receive(&received, 1000));
  EXPECT_EQ(DecodePacket(received.data(), received.size()), Sample());
}

}  // namespace
}  // namespace photomodel
