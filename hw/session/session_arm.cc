#include "hw/session/session_arm.h"

#include <filesystem>

#include "engine/stereo_rig.h"
#include "hw/pa10/pa10_arcnet_arm.h"
#include "hw/pa10/pa10_kinematics.h"
#include "hw/pa10/simulated_arm.h"
#include "hw/pa10/transport.h"

namespace photomodel {

SessionArmSpec SessionArmSpecFromJson(const JsonReader& arm, const std::string& folder) {
  arm.RejectUnknownKeys({"kind", "joints_deg", "config", "speed_fraction"});
  SessionArmSpec s;
  s.kind = arm.String("kind");
  if (s.kind != "none" && s.kind != "simulated" && s.kind.rfind("arcnet:", 0) != 0) {
    arm.Fail("kind", "expected \"none\", \"simulated\" or \"arcnet:IFACE\"");
  }
  if (arm.Has("joints_deg")) {
    const std::vector<double> deg = arm.NumberArray("joints_deg", kPa10Joints);
    JointVector q;
    for (int j = 0; j < kPa10Joints; ++j) q[j] = DegToRad(deg[j]);
    s.joints_rad = q;
  }
  if (arm.Has("config")) {
    const std::filesystem::path config = arm.String("config");
    s.pa10_config_path =
        config.is_absolute() ? config.string() : (std::filesystem::path(folder) / config).string();
  }
  s.speed_fraction = arm.NumberIn("speed_fraction", 1e-3, 1, 0.2);
  return s;
}

SessionArm::SessionArm(const SessionArmSpec& spec)
    : pa10_(spec.pa10_config_path.empty() ? Pa10Config::Default7C()
                                          : LoadPa10Config(spec.pa10_config_path)) {
  if (spec.kind == "simulated") {
    arm_ = std::make_unique<SimulatedArm>(pa10_);
  } else if (spec.kind.rfind("arcnet:", 0) == 0) {
    arm_ =
        std::make_unique<Pa10ArcnetArm>(OpenArcnetRawSocket(spec.kind.substr(7)), pa10_, &clock_);
  }
  if (!arm_) return;
  arm_->Start();
  if (spec.joints_rad) {
    const MoveResult r = arm_->MoveTo(*spec.joints_rad, spec.speed_fraction);
    if (!r.Ok()) {
      // The destructor does not run for a constructor that throws: stop the started arm here.
      try {
        arm_->Stop();
      } catch (const std::exception&) {
      }
      throw ArmError(arm_->Describe() + ": move to the observation pose: " + ToString(r.outcome) +
                     ": " + r.message);
    }
  }
}

SessionArm::~SessionArm() {
  try {
    Stop();
  } catch (const std::exception&) {
    // A stop that fails while unwinding has already been reported by the driver's outcome.
  }
}

Json SessionArm::HandMeta() const {
  if (!arm_) return nullptr;
  const ArmState state = arm_->State();
  Json joints = Json::array();
  for (double q : state.angles_rad) joints.push_back(RadToDeg(q));
  return {{"joints_deg", joints},
          {"world_from_hand", TransformToJson(WorldFromHand(pa10_, state.angles_rad))}};
}

void SessionArm::Stop() {
  if (!arm_ || stopped_) return;
  stopped_ = true;
  arm_->Stop();
}

}  // namespace photomodel
