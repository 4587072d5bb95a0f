// photomodel arm: PA10 forward kinematics (hand and camera poses in the world frame) and moves on
// the simulated arm or the real one over ARCNET.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/commands.h"
#include "engine/error.h"
#include "engine/stereo_rig.h"
#include "hw/pa10/pa10_arcnet_arm.h"
#include "hw/pa10/pa10_kinematics.h"
#include "hw/pa10/simulated_arm.h"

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
}

}  // namespace

int RunArm(int argc, char** argv) {
  Args args(
      "arm",
      "PA10 arm. `arm fk --joints-deg ...` prints the flange, hand and (with --rig) camera "
      "poses in the world (robot base) frame; `arm move --joints-deg ... --simulate` or "
      "`--arcnet IFACE` moves the arm there; `arm config` prints the PA10 JSON (defaults or "
      "--config). DH parameters and the protocol's assumptions: hw/README.md.",
      {{"joints-deg", "S1,...,W2", "seven joint angles in degrees"},
       {"config", "FILE", "PA10 JSON (DH, joint limits, flange_from_hand); default: PA10-7C"},
       {"rig", "FILE", "rig JSON: also print the cameras' poses in the world"},
       {"speed", "FRACTION", "move at this fraction (0, 1] of the speed limits (default 0.2)"},
       {"simulate", "", "move the simulated arm"},
       {"arcnet", "IFACE", "move the real arm over this ARCNET interface (e.g. arc0)"}},
      argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  if (args.Positional().size() != 1)
    throw InputError("arm", "expected one action: fk, move or config");
  const std::string action = args.Positional()[0];
  const Pa10Config config =
      args.Has("config") ? LoadPa10Config(args.Get("config")) : Pa10Config::Default7C();
  if (action == "config") {
    std::cout << Pa10ConfigToJson(config).dump(2) << "\n";
    return 0;
  }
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
  if (action != "move")
    throw InputError("arm", "unknown action \"" + action + "\", expected fk, move or config");
  const double speed = args.GetDouble("speed", 0.2);
  if (args.Has("simulate") == args.Has("arcnet")) {
    throw InputError("arm move", "expected exactly one of --simulate and --arcnet IFACE");
  }
  std::unique_ptr<Arm> arm;
  SteadyClock clock;
  if (args.Has("simulate")) {
    arm = std::make_unique<SimulatedArm>(config);
  } else {
    arm = std::make_unique<Pa10ArcnetArm>(OpenArcnetRawSocket(args.Get("arcnet")), config, &clock);
  }
  arm->Start();
  const MoveResult r = arm->MoveTo(q, speed);
  std::printf("%s: %s%s%s after %d cycles, %.3f s\n", arm->Describe().c_str(),
              ToString(r.outcome).c_str(), r.message.empty() ? "" : ": ", r.message.c_str(),
              r.cycles, r.duration_s);
  PrintState(r.final_state);
  PrintTransform("hand in world", WorldFromHand(config, r.final_state.angles_rad));
  arm->Stop();
  return r.Ok() ? 0 : 1;
}

}  // namespace photomodel::cli
