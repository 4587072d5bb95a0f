#include "hw/session/capture_session.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/videoio.hpp>

#include "datasets/dataset_manifest.h"
#include "datasets/image_io.h"
#include "engine/error.h"
#include "engine/photo_model.h"
#include "engine/stereo_rig.h"
#include "hw/camera/stereo_capture.h"
#include "hw/pa10/clock.h"
#include "hw/pa10/pa10_arcnet_arm.h"
#include "hw/pa10/pa10_kinematics.h"
#include "hw/pa10/simulated_arm.h"

namespace photomodel {
namespace fs = std::filesystem;
namespace {

std::string Resolve(const fs::path& folder, const std::string& path) {
  return fs::path(path).is_absolute() ? path : (folder / path).string();
}

VideoSourceSpec ReadSource(const JsonReader& camera, const fs::path& folder) {
  VideoSourceSpec spec = ParseVideoSourceSpec(camera.String("source"), camera.Where("source"));
  if (spec.kind == VideoSourceKind::kImageSequence || spec.kind == VideoSourceKind::kVideoFile) {
    spec.target = Resolve(folder, spec.target);
  }
  return spec;
}

Condition ReadCondition(const JsonReader& r) {
  return Condition{r.String("light_source"), r.NumberIn("lux", 0, NAN)};
}

// One camera for single grabs (the model camera).
class SingleCamera {
 public:
  SingleCamera(const VideoSourceSpec& spec, const CameraSettings& settings) : spec_(spec) {
    OpenVideoCapture(spec, "model camera", &capture_);
    applied_ = ApplyCameraSettings(settings, &capture_);
  }
  cv::Mat Grab() {
    cv::Mat frame;
    if (!capture_.read(frame) || frame.empty()) {
      throw InputError("model camera (" + spec_.ToString() + ")",
                       "grab failed (end of the file or sequence, or the camera was lost)");
    }
    return ToRgb8(frame);
  }

 private:
  VideoSourceSpec spec_;
  cv::VideoCapture capture_;
  AppliedSettings applied_;
};

void Prompt(const CaptureSessionSpec& spec, const std::string& text, std::istream& in,
            std::ostream& out) {
  if (!spec.prompt) {
    out << text << "\n";
    return;
  }
  out << text << " [Enter] " << std::flush;
  std::string line;
  if (!std::getline(in, line))
    throw InputError("capture session", "input ended at a prompt (interrupted)");
}

std::optional<double> AskLux(const SessionCondition& c, bool prompt, std::istream& in,
                             std::ostream& out) {
  if (!prompt) return c.measured_lux;
  out << "  lux-meter reading"
      << (c.measured_lux ? " [" + std::to_string(*c.measured_lux) + "]" : "") << ": " << std::flush;
  std::string line;
  if (!std::getline(in, line)) throw InputError("capture session", "input ended at the lux prompt");
  if (line.empty()) return c.measured_lux;
  try {
    size_t used = 0;
    const double lux = std::stod(line, &used);
    if (used == line.size() && lux >= 0) return lux;
  } catch (const std::exception&) {
  }
  throw InputError("lux prompt", "\"" + line + "\" is not a non-negative number of lux");
}

}  // namespace

CaptureSessionSpec LoadCaptureSession(const std::string& path) {
  const Json json = ReadJsonFile(path);
  const JsonReader r(json, path);
  r.RequireObject();
  r.RejectUnknownKeys({"format", "version", "description", "cameras", "rig", "model_camera",
                       "cloths", "model_condition", "conditions", "repeats", "warmup_frames",
                       "prompt", "arm"});
  if (r.String("format") != "photomodel.capture_session") {
    r.Fail("format", "expected \"photomodel.capture_session\"");
  }
  if (r.Integer("version") != 1) r.Fail("version", "expected 1");
  const fs::path folder = fs::path(path).parent_path();
  CaptureSessionSpec s;
  s.description = r.String("description", "");
  const JsonReader cameras = r.Child("cameras");
  cameras.RejectUnknownKeys({"left", "right", "model"});
  const char* names[] = {"left", "right", "model"};
  VideoSourceSpec* sources[] = {&s.left, &s.right, &s.model};
  CameraSettings* settings[] = {&s.left_settings, &s.right_settings, &s.model_settings};
  for (int i = 0; i < 3; ++i) {
    const JsonReader camera = cameras.Child(names[i]);
    camera.RejectUnknownKeys({"source", "settings"});
    *sources[i] = ReadSource(camera, folder);
    if (camera.Has("settings")) *settings[i] = CameraSettingsFromJson(camera.Child("settings"));
  }
  s.rig_path = Resolve(folder, r.String("rig"));
  s.model_camera_path = Resolve(folder, r.String("model_camera"));
  const JsonReader cloths(json.at("cloths"), path, "cloths");
  if (cloths.ArraySize() == 0) r.Fail("cloths", "expected at least one cloth id");
  for (size_t i = 0; i < cloths.ArraySize(); ++i) {
    const Json& id = json["cloths"][i];
    if (!id.is_string() || id.get<std::string>().empty()) {
      throw InputError(cloths.Where("[" + std::to_string(i) + "]"), "expected a cloth id string");
    }
    s.cloths.push_back(id.get<std::string>());
  }
  const JsonReader model_condition = r.Child("model_condition");
  model_condition.RejectUnknownKeys({"light_source", "lux"});
  s.model_condition = ReadCondition(model_condition);
  const JsonReader conditions(json.at("conditions"), path, "conditions");
  if (conditions.ArraySize() == 0) r.Fail("conditions", "expected at least one light condition");
  for (size_t i = 0; i < conditions.ArraySize(); ++i) {
    const JsonReader c = conditions.Element(i);
    c.RejectUnknownKeys({"light_source", "lux", "measured_lux"});
    SessionCondition sc{ReadCondition(c), std::nullopt};
    if (c.Has("measured_lux")) sc.measured_lux = c.NumberIn("measured_lux", 0, NAN);
    s.conditions.push_back(sc);
  }
  s.repeats = r.IntegerIn("repeats", 1, 1000, 1);
  s.warmup_frames = r.IntegerIn("warmup_frames", 0, 10000, 0);
  s.prompt = r.Bool("prompt", true);
  if (r.Has("arm")) {
    const JsonReader arm = r.Child("arm");
    arm.RejectUnknownKeys({"kind", "joints_deg", "config", "speed_fraction"});
    s.arm = arm.String("kind");
    if (s.arm != "none" && s.arm != "simulated" && s.arm.rfind("arcnet:", 0) != 0) {
      arm.Fail("kind", "expected \"none\", \"simulated\" or \"arcnet:IFACE\"");
    }
    if (arm.Has("joints_deg")) {
      const std::vector<double> deg = arm.NumberArray("joints_deg", kPa10Joints);
      JointVector q;
      for (int j = 0; j < kPa10Joints; ++j) q[j] = DegToRad(deg[j]);
      s.arm_joints_rad = q;
    }
    if (arm.Has("config")) s.pa10_config_path = Resolve(folder, arm.String("config"));
    s.arm_speed_fraction = arm.NumberIn("speed_fraction", 1e-3, 1, 0.2);
  }
  return s;
}

CaptureSummary RunCaptureSession(const CaptureSessionSpec& spec, const std::string& out_dir,
                                 std::istream& in, std::ostream& out) {
  const fs::path dir(out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(out_dir, "cannot create the dataset folder: " + ec.message());
  const fs::path manifest_path = dir / "manifest.json";

  DatasetManifest m;
  if (fs::exists(manifest_path)) {
    std::vector<std::string> problems;
    m = ManifestFromJson(ReadJsonFile(manifest_path.string()), manifest_path.string(), &problems);
    if (!problems.empty()) {
      throw InputError(manifest_path.string(), "cannot continue this dataset: " + problems.front());
    }
    out << "continuing " << out_dir << ": " << m.frames.size() << " frames already captured\n";
  } else {
    m.description = spec.description;
    m.generator = {{"program", "photomodel capture"}};
  }
  const StereoRig rig = LoadRig(spec.rig_path);
  const ModelCamera model_camera = LoadModelCamera(spec.model_camera_path);
  SaveRig(rig, (dir / m.rig).string());
  SaveModelCamera(model_camera, (dir / m.model_camera).string());
  const auto save_manifest = [&] { WriteJsonFile(manifest_path.string(), ManifestToJson(m)); };
  const auto write_image = [&](const std::string& relative, const cv::Mat& image) {
    const fs::path path = dir / relative;
    fs::create_directories(path.parent_path());
    WriteImage(path.string(), image);
  };

  // The arm: moved to the observation pose once; its hand pose is recorded with every frame.
  const Pa10Config pa10 = spec.pa10_config_path.empty() ? Pa10Config::Default7C()
                                                        : LoadPa10Config(spec.pa10_config_path);
  SteadyClock clock;
  std::unique_ptr<Arm> arm;
  if (spec.arm == "simulated") {
    arm = std::make_unique<SimulatedArm>(pa10);
  } else if (spec.arm.rfind("arcnet:", 0) == 0) {
    arm = std::make_unique<Pa10ArcnetArm>(OpenArcnetRawSocket(spec.arm.substr(7)), pa10, &clock);
  }
  if (arm) {
    arm->Start();
    if (spec.arm_joints_rad) {
      const MoveResult r = arm->MoveTo(*spec.arm_joints_rad, spec.arm_speed_fraction);
      if (!r.Ok())
        throw ArmError(arm->Describe() + ": move to the observation pose: " + ToString(r.outcome) +
                       ": " + r.message);
    }
  }

  CaptureSummary summary;
  std::unique_ptr<SingleCamera> model_source;
  std::unique_ptr<StereoCapture> stereo;
  const auto fail = [&](const std::exception& e) {
    save_manifest();
    throw InputError(out_dir, std::string(e.what()) + "; the partial dataset (" +
                                  std::to_string(m.frames.size()) +
                                  " frames) is valid: run the session again to continue");
  };
  for (const std::string& cloth : spec.cloths) {
    const bool have_model =
        std::any_of(m.model_images.begin(), m.model_images.end(), [&](const ModelImageEntry& e) {
          return e.cloth_id == cloth && e.condition == spec.model_condition;
        });
    if (!have_model) {
      try {
        if (!model_source)
          model_source = std::make_unique<SingleCamera>(spec.model, spec.model_settings);
        Prompt(
            spec,
            cloth + ": model camera, background only (" + spec.model_condition.light_source + ")",
            in, out);
        const cv::Mat background = model_source->Grab();
        Prompt(spec, cloth + ": model camera, now lay the cloth on the background", in, out);
        const cv::Mat cloth_image = model_source->Grab();
        ModelImageEntry e{cloth, spec.model_condition,
                          ModelImagePath(cloth, spec.model_condition, "background"),
                          ModelImagePath(cloth, spec.model_condition, "cloth")};
        write_image(e.background, background);
        write_image(e.cloth, cloth_image);
        m.model_images.push_back(e);
      } catch (const InputError& e) {
        fail(e);
      }
      ++summary.model_images_written;
    }
    if (std::find(m.cloths.begin(), m.cloths.end(), cloth) == m.cloths.end())
      m.cloths.push_back(cloth);
    save_manifest();

    for (const SessionCondition& c : spec.conditions) {
      std::vector<int> missing;
      for (int r = 0; r < spec.repeats; ++r) {
        const FrameKey key{cloth, c.condition, r};
        const bool present = std::any_of(m.frames.begin(), m.frames.end(),
                                         [&](const FrameEntry& f) { return f.key == key; });
        ++summary.frames_total;
        if (present) {
          ++summary.frames_already_present;
        } else {
          missing.push_back(r);
        }
      }
      if (missing.empty()) continue;
      try {
        if (!stereo) {
          StereoCaptureOptions options{spec.left, spec.right, spec.left_settings,
                                       spec.right_settings, spec.warmup_frames};
          stereo = std::make_unique<StereoCapture>(options);
        }
        Prompt(spec,
               cloth + ": stereo pair, light " + c.condition.light_source + " at " +
                   LuxLabel(c.condition.lux) + " lx",
               in, out);
        const std::optional<double> lux = AskLux(c, spec.prompt, in, out);
        for (int r : missing) {
          const StereoGrab grab = stereo->Grab();
          FrameEntry f;
          f.key = FrameKey{cloth, c.condition, r};
          f.left = FrameImagePath(f.key, "left");
          f.right = FrameImagePath(f.key, "right");
          f.measured_lux = lux;
          f.meta = {{"capture", StereoGrabMetaToJson(grab)}, {"cameras", stereo->SettingsJson()}};
          if (arm) {
            const ArmState state = arm->State();
            Json joints = Json::array();
            for (double q : state.angles_rad) joints.push_back(RadToDeg(q));
            f.meta["hand"] = {
                {"joints_deg", joints},
                {"world_from_hand", TransformToJson(WorldFromHand(pa10, state.angles_rad))}};
          }
          write_image(f.left, grab.left_rgb);
          write_image(f.right, grab.right_rgb);
          m.frames.push_back(f);
          save_manifest();
          ++summary.frames_written;
        }
      } catch (const InputError& e) {
        fail(e);
      }
    }
  }
  if (arm) arm->Stop();
  save_manifest();
  return summary;
}

}  // namespace photomodel
