// The real PA10 driver against the simulated controller over a socket pair: moves through the
// protocol (S, C ... C, E), the controller's 10 ms watchdog, the driver's own late cycle, alarms
// named with their descriptions, limit breaches, a silent controller and out-of-sequence replies.
// Time is a FakeClock: the 2 ms cycle and the watchdog do not depend on this machine's load.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "hw/pa10/joint_trajectory.h"
#include "hw/pa10/pa10_arcnet_arm.h"
#include "hw/pa10/pa10_status.h"
#include "hw/pa10/simulated_arm.h"
#include "hw/pa10/simulated_controller.h"

namespace photomodel {
namespace {

// Wraps the driver's end: records every frame, and can advance the fake clock before the Nth
// send (the driver stalled after its own check: only the controller sees it late) or corrupt
// the Nth reply's frame number.
class TestTransport : public Transport {
 public:
  TestTransport(std::unique_ptr<Transport> inner, FakeClock* clock)
      : inner_(std::move(inner)), clock_(clock) {}
  std::string Describe() const override { return inner_->Describe(); }
  void Send(const ArcnetFrame& frame) override {
    if (++sent_ == stall_before_send) clock_->AdvanceUs(stall_us);
    sent_frames.push_back(frame);
    inner_->Send(frame);
  }
  bool Receive(ArcnetFrame* frame, int timeout_ms) override {
    if (!inner_->Receive(frame, timeout_ms)) return false;
    ++received_;
    if (received_ == corrupt_reply) (*frame)[4] ^= 0x2a;
    received_frames.push_back(*frame);
    return true;
  }

  int stall_before_send = -1;
  int64_t stall_us = 0;
  int corrupt_reply = -1;
  std::vector<ArcnetFrame> sent_frames, received_frames;

 private:
  std::unique_ptr<Transport> inner_;
  FakeClock* clock_;
  int sent_ = 0;
  int received_ = 0;
};

// A fake clock whose Nth sleep wakes `oversleep_us` late: the driver's own cycle is late.
class OversleepingClock : public FakeClock {
 public:
  void SleepUntilUs(int64_t time_us) override {
    FakeClock::SleepUntilUs(time_us);
    if (++sleeps_ == oversleep_at) AdvanceUs(oversleep_us);
  }
  int oversleep_at = -1;
  int64_t oversleep_us = 0;

 private:
  int sleeps_ = 0;
};

class Pa10ArmTest : public ::testing::Test {
 protected:
  // Generous reply timeout for replies that do come (a loaded machine must not fail the test).
  void Connect(int reply_timeout_ms = 10000) {
    auto [driver_end, controller_end] = MakeSocketPairTransports();
    controller_ = std::make_unique<SimulatedPa10Controller>(std::move(controller_end), config_,
                                                            &clock_, controller_options_);
    controller_->Run();
    auto transport = std::make_unique<TestTransport>(std::move(driver_end), &clock_);
    transport_ = transport.get();
    driver_options_.reply_timeout_ms = reply_timeout_ms;
    arm_ = std::make_unique<Pa10ArcnetArm>(
        std::move(transport), driver_config_ ? *driver_config_ : config_, &clock_, driver_options_);
  }
  void TearDown() override {
    arm_.reset();
    if (controller_) controller_->Shutdown();
  }

  static JointVector Target() {
    return {DegToRad(10), DegToRad(-20), DegToRad(5), DegToRad(30), 0, DegToRad(45), DegToRad(-15)};
  }
  // The controller's replies to motion commands, decoded.
  std::vector<MotionReply> Replies() const {
    std::vector<MotionReply> replies;
    for (const ArcnetFrame& f : transport_->received_frames) {
      const Pa10Frame frame = DecodeFrame(f);
      if (frame.type == 'C') replies.push_back(DecodeMotionReply(frame));
    }
    return replies;
  }

  Pa10Config config_ = Pa10Config::Default7C();
  std::optional<Pa10Config> driver_config_;
  SimulatedControllerOptions controller_options_;
  Pa10DriverOptions driver_options_;
  OversleepingClock clock_;
  std::unique_ptr<SimulatedPa10Controller> controller_;
  TestTransport* transport_ = nullptr;
  std::unique_ptr<Pa10ArcnetArm> arm_;
};

TEST_F(Pa10ArmTest, MovesAlongATrapezoidWithinTheSpeedLimitsAndReachesTheTarget) {
  Connect();
  arm_->Start();
  EXPECT_EQ(controller_->MessageLog(), "SCE");  // Start reads the arm: S, one braked C, E
  const MoveResult r = arm_->MoveTo(Target(), 0.5);
  ASSERT_TRUE(r.Ok()) << ToString(r.outcome) << ": " << r.message;
  for (int j = 0; j < kPa10Joints; ++j) {
    EXPECT_NEAR(r.final_state.angles_rad[j], Target()[j], 1e-4) << "joint " << j + 1;
    EXPECT_NEAR(controller_->Angles()[j], Target()[j], 1e-4);
  }
  // S2 (20 deg at half of 57 deg/s, 228 deg/s^2) sets the profile: 0.7018 s at cruise speed
  // plus one 0.125 s ramp = 0.827 s.
  const JointTrajectory trajectory(config_, {}, Target(), 0.5);
  EXPECT_NEAR(trajectory.DurationS(), 20.0 / 28.5 + 20.0 / 228 / (20.0 / 28.5), 1e-9);
  // One velocity command per cycle until the profile has ended (413 of them), plus the braked
  // first and last commands; a few more cycles would mean the arm lagged the profile.
  const int profile_cycles = static_cast<int>(trajectory.DurationS() / 0.002);
  EXPECT_EQ(profile_cycles, 413);
  EXPECT_GE(r.cycles, profile_cycles + 2);
  EXPECT_LE(r.cycles, profile_cycles + 4);
  EXPECT_NEAR(r.duration_s, (r.cycles - 1) * 0.002, 0.0021);  // fake clock: the cycles
  const std::string log = controller_->MessageLog();
  EXPECT_EQ(log.substr(0, 5), "SCESC");
  EXPECT_EQ(log.substr(log.size() - 2), "CE");
  EXPECT_EQ(log.find_first_not_of('C', 4), log.size() - 1);  // only C between S and E
  EXPECT_FALSE(controller_->Moving());
  EXPECT_FALSE(controller_->InControl());
  EXPECT_FALSE(controller_->AnyAlarm());

  // Reported speeds: within the fraction of each limit (one count of rounding), and S2 cruises.
  JointVector peak{};
  for (const MotionReply& reply : Replies()) {
    for (int j = 0; j < kPa10Joints; ++j)
      peak[j] = std::max(peak[j], std::abs(CountsToSpeed(reply.axes[j].speed)));
  }
  for (int j = 0; j < kPa10Joints; ++j)
    EXPECT_LE(peak[j], 0.5 * config_.MaxSpeedRadS(j) + 2e-4) << "joint " << j + 1;
  EXPECT_NEAR(peak[1], 0.5 * config_.MaxSpeedRadS(1), 0.01 * config_.MaxSpeedRadS(1));
  // Over 128 frames: the frame numbers wrapped from 0x7f to 0x00 and every reply matched.
  bool wrapped = false;
  for (size_t i = 1; i < transport_->sent_frames.size(); ++i) {
    wrapped = wrapped ||
              (transport_->sent_frames[i - 1][4] == 0x7f && transport_->sent_frames[i][4] == 0x00);
  }
  EXPECT_TRUE(wrapped);
}

TEST_F(Pa10ArmTest, MotionCommandsCarryServoPowerBrakeAndTheOptionalBits) {
  driver_options_.send_start_brake_release = true;
  driver_options_.stop_all_axes_on_alarm = true;
  Connect();
  arm_->Start();
  JointVector target{};
  target[0] = DegToRad(2);
  ASSERT_TRUE(arm_->MoveTo(target, 1.0).Ok());
  const std::string log = controller_->MessageLog();
  EXPECT_EQ(log.substr(0, 6), "SCESTC");  // the move: S, T, C...
  int braked = 0, released = 0;
  for (const ArcnetFrame& f : transport_->sent_frames) {
    const Pa10Frame frame = DecodeFrame(f);
    if (frame.type != 'C') continue;
    for (const ServoCommandWords& a : DecodeMotionCommand(frame).axes) {
      EXPECT_TRUE(a.status & servo_command::kServoPowerOn);
      EXPECT_TRUE(a.status & servo_command::kStopOnOtherAxisAlarm);
      EXPECT_FALSE(a.status & servo_command::kTorqueCommand);  // velocity mode
      EXPECT_EQ(a.torque, a.speed);  // the one value in both words, as the public driver does
      if (a.status & servo_command::kBrakeOn) {
        EXPECT_EQ(a.speed, 0);
        ++braked;
      } else {
        ++released;
      }
    }
  }
  EXPECT_EQ(braked, 3 * kPa10Joints);  // Start's read, the move's first and last commands
  EXPECT_GT(released, 0);
}

TEST_F(Pa10ArmTest, TargetsOutsideTheLimitsAndZeroSpeedsAreRejectedWithoutMotion) {
  Connect();
  arm_->Start();
  JointVector target = Target();
  target[3] = DegToRad(150);  // E1 limit 137 deg
  const MoveResult r = arm_->MoveTo(target, 0.5);
  EXPECT_EQ(r.outcome, MoveOutcome::kRejected);
  EXPECT_NE(r.message.find("joint 4"), std::string::npos) << r.message;
  EXPECT_EQ(r.cycles, 0);
  EXPECT_EQ(arm_->MoveTo(Target(), 0.0).outcome, MoveOutcome::kRejected);
  EXPECT_EQ(arm_->MoveTo(Target(), 1.5).outcome, MoveOutcome::kRejected);
  EXPECT_EQ(controller_->MessageLog(), "SCE");  // nothing sent for the rejected moves
}

TEST_F(Pa10ArmTest, NotStartedArmRejectsMoves) {
  Connect();
  EXPECT_EQ(arm_->MoveTo(Target(), 0.5).outcome, MoveOutcome::kRejected);
  EXPECT_EQ(controller_->MessageLog(), "");
}

TEST_F(Pa10ArmTest, ACommandWithinTheWatchdogAfterTheReplyIsAccepted) {
  Connect();
  arm_->Start();
  // Sends: S C E (Start), S C (move), then velocity commands; the 20th frame goes 2 + 7.9 ms
  // after the previous reply: within the 10 ms watchdog.
  transport_->stall_before_send = 20;
  transport_->stall_us = 7900;
  const MoveResult r = arm_->MoveTo(Target(), 0.5);
  EXPECT_TRUE(r.Ok()) << r.message;
}

TEST_F(Pa10ArmTest, ALateCommandTripsTheControllersWatchdogAndTheAlarmIsNamed) {
  Connect();
  arm_->Start();
  transport_->stall_before_send = 20;
  transport_->stall_us = 8100;  // 2 + 8.1 ms after the previous reply: beyond 10 ms
  const MoveResult r = arm_->MoveTo(Target(), 0.5);
  EXPECT_EQ(r.outcome, MoveOutcome::kAlarm);
  EXPECT_NE(r.message.find("controller: alarm 0x0050 communication with the host timed out"),
            std::string::npos)
      << r.message;
  EXPECT_EQ(r.cycles, 20 - 3 - 2 + 1);  // the braked first command and 15 velocity commands
  EXPECT_FALSE(controller_->Moving());
  EXPECT_TRUE(r.final_state.alarm);
  // Moves are refused until the alarm is cleared.
  const MoveResult refused = arm_->MoveTo(Target(), 0.5);
  EXPECT_EQ(refused.outcome, MoveOutcome::kRejected);
  EXPECT_NE(refused.message.find("alarm active"), std::string::npos) << refused.message;
  EXPECT_THROW(arm_->Start(), ArmError);
  arm_->ClearAlarm();
  EXPECT_NE(controller_->MessageLog().find("AAAAAAASCE"), std::string::npos);
  arm_->Start();
  const MoveResult again = arm_->MoveTo(Target(), 0.5);
  EXPECT_TRUE(again.Ok()) << again.message;
}

TEST_F(Pa10ArmTest, TheDriversOwnLateCycleIsACommunicationTimeout) {
  Connect();
  arm_->Start();
  // After 10 velocity commands the driver wakes 15 ms late for its 11th cycle.
  clock_.oversleep_at = 11;
  clock_.oversleep_us = 15000;
  const MoveResult r = arm_->MoveTo(Target(), 0.5);
  EXPECT_EQ(r.outcome, MoveOutcome::kCommTimeout);
  EXPECT_NE(r.message.find("beyond its 10.0 ms watchdog"), std::string::npos) << r.message;
  // The braking command that follows is itself late: the controller names its alarm.
  EXPECT_NE(r.message.find("controller reports: controller: alarm 0x0050"), std::string::npos)
      << r.message;
  EXPECT_EQ(r.cycles, 11);
  EXPECT_FALSE(controller_->Moving());
  EXPECT_FALSE(controller_->InControl());
}

TEST_F(Pa10ArmTest, AServoAlarmDuringAMoveStopsTheArmAndIsNamed) {
  Connect();
  arm_->Start();
  controller_->InjectServoAlarm(5, 0x0090, /*after_frames=*/30);
  const MoveResult r = arm_->MoveTo(Target(), 0.5);
  EXPECT_EQ(r.outcome, MoveOutcome::kAlarm);
  EXPECT_EQ(r.message, "joint 6: alarm 0x0090 motor torque fault");
  EXPECT_TRUE(r.final_state.alarm);
  EXPECT_EQ(AlarmCode(r.final_state.servo_status[5]), 0x0090);
  EXPECT_FALSE(controller_->Moving());  // the other axes were braked by the driver
  EXPECT_FALSE(controller_->InControl());
}

TEST_F(Pa10ArmTest, AnArmAlarmDuringAMoveIsNamed) {
  Connect();
  arm_->Start();
  controller_->InjectArmAlarm(0x0110, /*after_frames=*/10);
  const MoveResult r = arm_->MoveTo(Target(), 0.5);
  EXPECT_EQ(r.outcome, MoveOutcome::kAlarm);
  EXPECT_EQ(r.message, "controller: alarm 0x0110 emergency stop switch closed");
}

TEST_F(Pa10ArmTest, AReportedSpeedBeyondTheLimitsIsABreach) {
  // E1 runs away at 3 rad/s (its limit: 114 deg/s = 1.99 rad/s) as soon as it is released.
  controller_options_.runaway_axis = 3;
  controller_options_.runaway_speed_rad_s = 3.0;
  Connect();
  arm_->Start();
  const MoveResult r = arm_->MoveTo(Target(), 0.5);
  EXPECT_EQ(r.outcome, MoveOutcome::kLimitBreach);
  EXPECT_NE(r.message.find("joint 4 reported at 171.89 deg/s"), std::string::npos) << r.message;
  EXPECT_EQ(r.cycles, 2);
  EXPECT_FALSE(controller_->Moving());
  EXPECT_FALSE(r.final_state.brakes_released);
}

TEST_F(Pa10ArmTest, CommandedSpeedBeyondTheControllersLimitRaisesItsAlarm) {
  Pa10Config fast = config_;  // the driver believes in a faster S2 than the controller allows
  fast.limits[1].max_speed_deg_s = 120;
  driver_config_ = fast;
  Connect();
  arm_->Start();
  const MoveResult r = arm_->MoveTo(Target(), 1.0);
  EXPECT_EQ(r.outcome, MoveOutcome::kAlarm);
  EXPECT_EQ(r.message, "joint 2: alarm 0x00F0 velocity limit exceeded");
}

TEST_F(Pa10ArmTest, ASilentControllerIsNoReplyAndTheArmIsBraked) {
  Connect(/*reply_timeout_ms=*/100);  // the timeout only ever expires for real here
  arm_->Start();
  controller_->SetReplyBudget(2 + 4);  // the move's S and braked C, 4 cycles, then silence
  const MoveResult r = arm_->MoveTo(Target(), 0.5);
  EXPECT_EQ(r.outcome, MoveOutcome::kNoReply);
  EXPECT_NE(r.message.find("no reply to motion command ('C')"), std::string::npos) << r.message;
  EXPECT_EQ(r.cycles, 1 + 4);
  // The braking command and the stop were sent: the controller processes them without answering
  // (its thread may lag on a loaded machine, so wait with a generous bound).
  for (int i = 0; i < 1000 && controller_->InControl(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_FALSE(controller_->Moving());
  EXPECT_FALSE(controller_->InControl());
}

TEST_F(Pa10ArmTest, AnOutOfSequenceReplyIsAProtocolErrorAndTheArmIsBraked) {
  Connect();
  transport_->corrupt_reply = 3 + 2 + 6;  // Start's three, the move's S and C, then the 6th cycle
  arm_->Start();
  const MoveResult r = arm_->MoveTo(Target(), 0.5);
  EXPECT_EQ(r.outcome, MoveOutcome::kProtocolError);
  EXPECT_NE(r.message.find("unexpected reply to motion command"), std::string::npos) << r.message;
  EXPECT_EQ(r.cycles, 1 + 5);
  EXPECT_FALSE(controller_->Moving());  // the braking command was answered, so processed
  EXPECT_FALSE(r.final_state.brakes_released);
}

TEST_F(Pa10ArmTest, StartMeetingAnAlarmThrowsAndNamesIt) {
  Connect();
  controller_->InjectServoAlarm(2, 0x00E0);
  try {
    arm_->Start();
    FAIL() << "Start() accepted an alarmed arm";
  } catch (const ArmError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 3: alarm 0x00E0 over current"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(controller_->MessageLog(), "SCE");
  EXPECT_EQ(arm_->MoveTo(Target(), 0.5).outcome, MoveOutcome::kRejected);
  const ArmState state = arm_->State();
  EXPECT_TRUE(state.alarm);
  EXPECT_EQ(DescribeServoStatus(state.servo_status[2]).back(), "alarm 0x00E0 over current");
}

TEST(SimulatedArmTest, RunsTheDriverThroughTheSimulatedController) {
  SimulatedArm arm;
  EXPECT_EQ(arm.MoveTo({}, 0.5).outcome, MoveOutcome::kRejected);  // not started
  arm.Start();
  JointVector target{};
  target[1] = DegToRad(20);
  const MoveResult r = arm.MoveTo(target, 0.5);
  ASSERT_TRUE(r.Ok()) << r.message;
  EXPECT_NEAR(arm.State().angles_rad[1], target[1], 1e-4);
  EXPECT_EQ(arm.Controller().MessageLog().substr(0, 5), "SCESC");
  EXPECT_GT(arm.SimulatedClock().NowUs(), 800000);  // simulated time: the move's 0.83 s
  arm.Controller().InjectServoAlarm(2, 0x00E0, 10);
  const MoveResult alarmed = arm.MoveTo({}, 1.0);
  EXPECT_EQ(alarmed.outcome, MoveOutcome::kAlarm);
  EXPECT_EQ(alarmed.message, "joint 3: alarm 0x00E0 over current");
  EXPECT_THROW(arm.Start(), ArmError);
  arm.ClearAlarm();
  EXPECT_NO_THROW(arm.Start());
}

}  // namespace
}  // namespace photomodel
