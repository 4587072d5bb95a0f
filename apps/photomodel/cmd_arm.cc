// photomodel arm: PA10 forward kinematics (hand and camera poses in the world frame); moves, status
// and alarm clearing on the simulated arm or the real one over ARCNET.
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/photomodel/cli_args.h"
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

JointVector ParseJointsDeg(const std::string& text) {
  JointVector q{};
  std::stringstream stream(text);
  std::string item;
  int n = 0;
  while (std::getline(stream, item, ',')) {
    if (n >= kPa10Joints) break;
    try {
      size_t used = 0;
      q[n] = DegToRad(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("--joints-deg",
                       "\"" + item + "\" is not a number (expected 7 angles in degrees)");
    }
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

std::unique_ptr<Arm> OpenArm(const Args& args, const Pa10Config& config, Clock* clock,
                             const std::string& action) {
  if (args.Has("simulate") == args.Has("arcnet")) {
    throw InputError("arm " + action, "expected exactly one of --simulate and --arcnet IFACE");
  }
  if (args.Has("simulate")) {
    Pa10DriverOptions options = SimulatedArm::SimulationDriverOptions();
    options.send_start_brake_release = args.Has("start-brake-release");
    return std::make_unique<SimulatedArm>(config, SimulatedControllerOptions{}, options);
  }
  Pa10DriverOptions options;
  options.send_start_brake_release = args.Has("start-brake-release");
  return std::make_unique<Pa10ArcnetArm>(OpenArcnetRawSocket(args.Get("arcnet")), config, clock,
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
int MoveToHandPose(const Args& args, const Pa10Config& config) {
  if (args.Has("joints-deg")) {
    throw InputError("arm move", "expected one of --joints-deg and --hand-pose, not both");
  }
  const std::string path = args.Get("hand-pose");
  const RigidTransform world_from_hand = TransformFromJson(JsonReader(ReadJsonFile(path), path));
  const double speed = args.GetDouble("speed", 0.2);
  if (const std::string why = CheckTarget(config, {}, speed); !why.empty())
    throw InputError("--speed", why);
  SteadyClock clock;
  const std::unique_ptr<Arm> arm = OpenArm(args, config, &clock, "move");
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

}  // namespace

int RunArm(int argc, char** argv) {
  Args args(
      "arm",
      "PA10 arm. `arm fk --joints-deg ...` prints the flange, hand and (with --rig) camera "
      "poses in the world (robot base) frame; `arm move --joints-deg ... --simulate` or "
      "`--arcnet IFACE` moves the arm there (or `--hand-pose FILE`: where inverse kinematics "
      "puts the hand there); `arm status` reads and decodes the controller's "
      "status words (`--table`: the status bits and alarm codes); `arm clear-alarm` clears the "
      "servos' alarms; `arm config` prints the PA10 JSON (defaults or --config). DH parameters "
      "and the protocol: hw/README.md.",
      {{"joints-deg", "S1,...,W2", "seven joint angles in degrees"},
       {"hand-pose", "FILE",
        "arm move: a hand pose in the world (a TRANSFORM JSON, as in the rig JSON); the angles "
        "come from inverse kinematics near the current ones"},
       {"config", "FILE", "PA10 JSON (DH, joint limits, flange_from_hand); default: PA10-7C"},
       {"rig", "FILE", "rig JSON: also print the cameras' poses in the world"},
       {"speed", "FRACTION", "move at this fraction (0, 1] of the speed limits (default 0.2)"},
       {"simulate", "", "the simulated arm (the driver against a simulated controller)"},
       {"arcnet", "IFACE", "the real arm over this ARCNET interface (e.g. arc0)"},
       {"start-brake-release", "", "also send 'T' after 'S' before moving (hw/README.md)"},
       {"table", "", "arm status: print the status bits and alarm codes"}},
      argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  if (args.Positional().size() != 1)
    throw InputError("arm", "expected one action: fk, move, status, clear-alarm or config");
  const std::string action = args.Positional()[0];
  const Pa10Config config =
      args.Has("config") ? LoadPa10Config(args.Get("config")) : Pa10Config::Default7C();
  if (action == "config") {
    std::cout << Pa10ConfigToJson(config).dump(2) << "\n";
    return 0;
  }
  SteadyClock clock;
  if (action == "status" || action == "clear-alarm") {
    if (action == "status" && args.Has("table")) {
      std::cout << StatusTablesText();
      return 0;
    }
    const std::unique_ptr<Arm> arm = OpenArm(args, config, &clock, action);
    if (action == "clear-alarm") arm->ClearAlarm();
    const ArmState state = arm->State();
    std::printf("%s\n", arm->Describe().c_str());
    PrintStatus(state);
    return state.alarm ? 1 : 0;
  }
  if (action != "fk" && action != "move") {
    throw InputError("arm", "unknown action \"" + action +
                                "\", expected fk, move, status, clear-alarm or config");
  }
  if (action == "move" && args.Has("hand-pose")) return MoveToHandPose(args, config);
  const JointVector q = ParseJointsDeg(args.Get("joints-deg"));
  if (action == "fk") {
    if (!config.WithinLimits(q)) std::fprintf(stderr, "warning: joint angles outside the limits\n");
    const RigidTransform world_from_hand = WorldFromHand(config, q);
    PrintTransform("flange in world", WorldFromFlange(config, q));
    PrintTransform("hand in world", world_from_hand);
    if (args.Has("rig")) {
      const StereoRig rig = LoadRig(args.Get("rig"));
      PrintTransform("left camera", WorldFromCamera(world_from_hand, rig.left));
      PrintTransform("right camera", WorldFromCamera(world_from_hand, rig.right));
    }
    return 0;
  }
  const double speed = args.GetDouble("speed", 0.2);
  // A target beyond a joint limit or a zero speed is bad input, refused before any motion.
  if (const std::string why = CheckTarget(config, q, speed); !why.empty()) {
    throw InputError(why.rfind("speed", 0) == 0 ? "--speed" : "--joints-deg", why);
  }
  const std::unique_ptr<Arm> arm = OpenArm(args, config, &clock, action);
  arm->Start();
  return Move(arm.get(), q, speed);
}

}  // namespace photomodel::cli
