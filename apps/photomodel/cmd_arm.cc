// photomodel arm: PA10 forward kinematics (hand and camera poses in the world frame); moves, status
// and alarm clearing on the simulated arm or the real one over ARCNET.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "apps/photomodel/cli_numbers.h"
#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
#include "engine/error.h"
#include "engine/json_reader.h"
#include "engine/stereo_rig.h"
#include "hw/pa10/pa10_arcnet_arm.h"
#include "hw/pa10/pa10_inverse_kinematics.h"
#include "hw/pa10/pa10_kinematics.h"
#include "hw/pa10/pa10_status.h"
#include "hw/pa10/simulated_arm.h"
#include "hw/pa10/transport.h"

namespace photomodel::cli {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct ArmArgs {
  std::string action;
  std::optional<std::string> joints_deg, hand_pose, config, rig, arcnet;
  std::optional<double> speed;
  bool simulate = false, start_brake_release = false, table = false;
};

JointVector ParseJointsDeg(const std::string& text) {
  JointVector q{};
  std::stringstream stream(text);
  std::string item;
  int n = 0;
  while (std::getline(stream, item, ',')) {
    if (n >= kPa10Joints) break;
    const std::optional<double> deg = ParseDecimalNumber(item);
    if (!deg || !std::isfinite(*deg))
      throw InputError("--joints-deg",
                       "\"" + item + "\" is not a number (expected 7 angles in degrees)");
    q[n] = DegToRad(*deg);
    ++n;
  }
  if (n != kPa10Joints || std::getline(stream, item, ',')) {
    throw InputError("--joints-deg", "\"" + text +
                                         "\": expected 7 comma-separated angles in degrees "
                                         "(S1,S2,S3,E1,E2,W1,W2)");
  }
  return q;
}

void PrintTransform(const char* name, const RigidTransform& t) {
  const Eigen::Vector3d p = t.translation();
  const Eigen::Vector3d z = t.linear().col(2);
  std::printf("%-18s position (%.2f, %.2f, %.2f) mm, z axis (%.4f, %.4f, %.4f)\n", name, p.x(),
              p.y(), p.z(), z.x(), z.y(), z.z());
}

void PrintState(const ArmState& s) {
  std::printf("joints (deg)     ");
  for (double q : s.angles_rad) std::printf(" %8.3f", RadToDeg(q));
  std::printf("\nservo %s, brakes %s%s%s\n", s.servo_on ? "on" : "off",
              s.brakes_released ? "released" : "on", s.alarm ? ", ALARM: " : "",
              s.alarm_text.c_str());
  if (!s.warning_text.empty()) std::printf("warning: %s\n", s.warning_text.c_str());
}

// Every axis's angle, speed, torque and status word, decoded (pa10_status.h).
void PrintStatus(const ArmState& s) {
  std::printf("axis  angle (deg)  speed (deg/s)  torque (N m)  status\n");
  for (int j = 0; j < kPa10Joints; ++j) {
    std::string flags;
    for (const std::string& line : DescribeServoStatus(s.servo_status[j]))
      flags += (flags.empty() ? "" : ", ") + line;
    std::printf("%4d  %11.4f  %13.3f  %12.4f  0x%04X %s\n", j + 1, RadToDeg(s.angles_rad[j]),
                RadToDeg(s.speeds_rad_s[j]), s.torques_nm[j], s.servo_status[j], flags.c_str());
  }
  std::string flags;
  for (const std::string& line : DescribeArmStatus(s.arm_status))
    flags += (flags.empty() ? "" : ", ") + line;
  std::printf("arm   0x%04X %s\n", s.arm_status, flags.c_str());
  PrintState(s);
}

std::unique_ptr<Arm> OpenArm(const ArmArgs& args, const Pa10Config& config, Clock* clock) {
  if (args.simulate == args.arcnet.has_value()) {
    throw InputError("arm " + args.action, "expected exactly one of --simulate and --arcnet IFACE");
  }
  if (args.simulate) {
    Pa10DriverOptions options = SimulatedArm::SimulationDriverOptions();
    options.send_start_brake_release = args.start_brake_release;
    return std::make_unique<SimulatedArm>(config, SimulatedControllerOptions{}, options);
  }
  Pa10DriverOptions options;
  options.send_start_brake_release = args.start_brake_release;
  return std::make_unique<Pa10ArcnetArm>(OpenArcnetRawSocket(*args.arcnet), config, clock,
                                         options);
}

int Move(Arm* arm, const JointVector& q, double speed) {
  const MoveResult r = arm->MoveTo(q, speed);
  std::printf("%s: %s%s%s after %d cycles, %.3f s\n", arm->Describe().c_str(),
              ToString(r.outcome).c_str(), r.message.empty() ? "" : ": ", r.message.c_str(),
              r.cycles, r.duration_s);
  PrintState(r.final_state);
  PrintTransform("hand in world", WorldFromHand(arm->Config(), r.final_state.angles_rad));
  arm->Stop();
  return r.Ok() ? 0 : 1;
}

// `arm move --hand-pose FILE`: inverse kinematics from the arm's current angles, then the move.
int MoveToHandPose(const ArmArgs& args, const Pa10Config& config) {
  const std::string& path = *args.hand_pose;
  const RigidTransform world_from_hand = TransformFromJson(JsonReader(ReadJsonFile(path), path));
  const double speed = args.speed.value_or(0.2);
  if (const std::string why = CheckTarget(config, {}, speed); !why.empty())
    throw InputError("--speed", why);
  SteadyClock clock;
  const std::unique_ptr<Arm> arm = OpenArm(args, config, &clock);
  arm->Start();
  const JointVector from = arm->State().angles_rad;
  std::string why;
  const std::optional<JointVector> q = SolveHandPose(config, world_from_hand, from, &why);
  if (!q) throw InputError(path, why);
  std::printf("joints for the hand pose (deg)");
  for (double a : *q) std::printf(" %.3f", RadToDeg(a));
  std::printf("\n");
  return Move(arm.get(), *q, speed);
}

int ArmCommand(const ArmArgs& args) {
  const std::string& action = args.action;
  const Pa10Config config = args.config ? LoadPa10Config(*args.config) : Pa10Config::Default7C();
  if (action == "config") {
    std::cout << Pa10ConfigToJson(config).dump(2) << "\n";
    return 0;
  }
  SteadyClock clock;
  if (action == "status" || action == "clear-alarm") {
    if (action == "status" && args.table) {
      std::cout << StatusTablesText();
      return 0;
    }
    const std::unique_ptr<Arm> arm = OpenArm(args, config, &clock);
    if (action == "clear-alarm") arm->ClearAlarm();
    const ArmState state = arm->State();
    std::printf("%s\n", arm->Describe().c_str());
    PrintStatus(state);
    return state.alarm ? 1 : 0;
  }
  if (action == "move" && args.hand_pose) return MoveToHandPose(args, config);
  const JointVector q = ParseJointsDeg(Required(args.joints_deg, "--joints-deg"));
  if (action == "fk") {
    if (!config.WithinLimits(q)) std::fprintf(stderr, "warning: joint angles outside the limits\n");
    const RigidTransform world_from_hand = WorldFromHand(config, q);
    PrintTransform("flange in world", WorldFromFlange(config, q));
    PrintTransform("hand in world", world_from_hand);
    if (args.rig) {
      const StereoRig rig = LoadRig(*args.rig);
      PrintTransform("left camera", WorldFromCamera(world_from_hand, rig.left));
      PrintTransform("right camera", WorldFromCamera(world_from_hand, rig.right));
    }
    return 0;
  }
  const double speed = args.speed.value_or(0.2);
  // A target beyond a joint limit or a zero speed is bad input, refused before any motion.
  if (const std::string why = CheckTarget(config, q, speed); !why.empty()) {
    throw InputError(why.rfind("speed", 0) == 0 ? "--speed" : "--joints-deg", why);
  }
  const std::unique_ptr<Arm> arm = OpenArm(args, config, &clock);
  arm->Start();
  return Move(arm.get(), q, speed);
}

}  // namespace

Command AddArmCommand(CLI::App& parent) {
  CLI::App* cmd =
      parent.add_subcommand("arm", "PA10 kinematics and simulated/ARCNET arm moves");
  cmd->footer(
      "ACTION: fk --joints-deg ... prints the flange, hand and (with --rig) camera poses in the "
      "world (robot base) frame; move --joints-deg ... --simulate or --arcnet IFACE moves the arm "
      "there (or --hand-pose FILE: where inverse kinematics puts the hand there); status reads "
      "and decodes the controller's status words (--table: the status bits and alarm codes); "
      "clear-alarm clears the servos' alarms; config prints the PA10 JSON (defaults or --config). "
      "DH parameters and the protocol: hw/README.md.");
  auto a = std::make_shared<ArmArgs>();
  cmd->add_option("ACTION", a->action, "fk, move, status, clear-alarm or config")
      ->required()
      ->check(CLI::IsMember({"fk", "move", "status", "clear-alarm", "config"}));
  CLI::Option* joints =
      cmd->add_option("--joints-deg", a->joints_deg, "seven joint angles in degrees")
          ->type_name("S1,...,W2");
  AddInputFile(*cmd, "--hand-pose", a->hand_pose, InputKind::kRig,
               "arm move: a hand pose in the world (a TRANSFORM JSON, as in the rig JSON); the "
               "angles come from inverse kinematics near the current ones")
      ->excludes(joints);
  AddInputFile(*cmd, "--config", a->config, InputKind::kRig,
               "PA10 JSON (DH, joint limits, flange_from_hand); default: PA10-7C");
  AddInputFile(*cmd, "--rig", a->rig, InputKind::kRig,
               "rig JSON: also print the cameras' poses in the world");
  // The range is CheckTarget's (pa10 driver), refused there with the arm's own message.
  AddNumber(*cmd, "--speed", a->speed, -kInfinity, kInfinity, false,
            "move at this fraction (0, 1] of the speed limits (default 0.2)");
  CLI::Option* simulate = cmd->add_flag(
      "--simulate", a->simulate, "the simulated arm (the driver against a simulated controller)");
  cmd->add_option("--arcnet", a->arcnet, "the real arm over this ARCNET interface (e.g. arc0)")
      ->type_name("IFACE")
      ->excludes(simulate);
  cmd->add_flag("--start-brake-release", a->start_brake_release,
                "also send 'T' after 'S' before moving (hw/README.md)");
  cmd->add_flag("--table", a->table, "arm status: print the status bits and alarm codes");
  return {cmd, [a] { return ArmCommand(*a); }};
}

}  // namespace photomodel::cli
