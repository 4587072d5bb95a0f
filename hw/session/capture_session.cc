#include "hw/session/capture_session.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "engine/error.h"
#include "engine/photo_model.h"
#include "engine/stereo_rig.h"
#include "hw/session/dataset_recorder.h"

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

}  // namespace

StereoCaptureOptions CaptureSessionSpec::StereoOptions() const {
  return StereoCaptureOptions{left, right, left_settings, right_settings, warmup_frames};
}

CaptureSessionSpec CaptureSessionFromJson(const JsonReader& r, const std::string& folder_text,
                                          SessionUse use) {
  r.RequireObject();
  if (use == SessionUse::kCaptureFile) {
    r.RejectUnknownKeys({"format", "version", "description", "cameras", "rig", "model_camera",
                         "cloths", "model_condition", "conditions", "repeats", "warmup_frames",
                         "prompt", "arm"});
    if (r.String("format") != "photomodel.capture_session")
      r.Fail("format", "expected \"photomodel.capture_session\"");
    if (r.Integer("version") != 1) r.Fail("version", "expected 1");
  } else {
    r.RejectUnknownKeys({"description", "cameras", "rig", "model_camera", "cloths", "conditions",
                         "repeats", "warmup_frames", "prompt", "arm"});
  }
  const fs::path folder(folder_text);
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
  const JsonReader cloths = r.ArrayMember("cloths");
  if (cloths.ArraySize() == 0) r.Fail("cloths", "expected at least one cloth id");
  for (size_t i = 0; i < cloths.ArraySize(); ++i) {
    const Json& id = cloths.Element(i).json();
    if (!id.is_string() || id.get<std::string>().empty()) {
      throw InputError(cloths.Where("[" + std::to_string(i) + "]"), "expected a cloth id string");
    }
    for (const std::string& earlier : s.cloths)
      if (earlier == id.get<std::string>())
        throw InputError(cloths.Where("[" + std::to_string(i) + "]"),
                         "\"" + earlier + "\" listed twice");
    s.cloths.push_back(id.get<std::string>());
  }
  if (use == SessionUse::kCaptureFile) {
    const JsonReader model_condition = r.Child("model_condition");
    model_condition.RejectUnknownKeys({"light_source", "lux"});
    s.model_condition = ReadCondition(model_condition);
  }
  const JsonReader conditions = r.ArrayMember("conditions");
  if (conditions.ArraySize() == 0) r.Fail("conditions", "expected at least one light condition");
  for (size_t i = 0; i < conditions.ArraySize(); ++i) {
    const JsonReader c = conditions.Element(i);
    c.RejectUnknownKeys({"light_source", "lux", "measured_lux"});
    SessionCondition sc{ReadCondition(c), std::nullopt};
    if (c.Has("measured_lux")) sc.measured_lux = c.NumberIn("measured_lux", 0, NAN);
    for (const SessionCondition& earlier : s.conditions)
      if (earlier.condition == sc.condition)
        c.Fail("", sc.condition.light_source + " at " + LuxLabel(sc.condition.lux) +
                       " lx listed twice");
    s.conditions.push_back(sc);
  }
  s.repeats = r.IntegerIn("repeats", 1, 1000, 1);
  s.warmup_frames = r.IntegerIn("warmup_frames", 0, 10000, 0);
  s.prompt = r.Bool("prompt", true);
  if (r.Has("arm")) s.arm = SessionArmSpecFromJson(r.Child("arm"), folder_text);
  return s;
}

CaptureSessionSpec LoadCaptureSession(const std::string& path) {
  const Json json = ReadJsonFile(path, InputKind::kManifest);
  return CaptureSessionFromJson(JsonReader(json, path), fs::path(path).parent_path().string(),
                                SessionUse::kCaptureFile);
}

ModelImagePair CaptureModelImages(SingleCamera& camera, const std::string& cloth_id,
                                  const Condition& condition, bool prompt, std::istream& in,
                                  std::ostream& out) {
  ModelImagePair images;
  OperatorStep(cloth_id + ": model camera, background only (" + condition.light_source + " at " +
                   LuxLabel(condition.lux) + " lx)",
               prompt, in, out);
  images.background_rgb = camera.Grab();
  OperatorStep(cloth_id + ": model camera, now lay the cloth on the background", prompt, in, out);
  images.cloth_rgb = camera.Grab();
  return images;
}

std::vector<FrameKey> SessionKeys(const CaptureSessionSpec& spec) {
  std::vector<FrameKey> keys;
  for (const std::string& cloth : spec.cloths)
    for (const SessionCondition& c : spec.conditions)
      for (int r = 0; r < spec.repeats; ++r) keys.push_back(FrameKey{cloth, c.condition, r});
  return keys;
}

FrameEntry CapturedFrameEntry(const StereoFrame& frame, std::optional<double> measured_lux,
                              const SessionArm& arm) {
  FrameEntry f;
  f.key = frame.meta.key;
  f.measured_lux = measured_lux;
  f.meta = frame.meta.extra;
  if (arm.Active()) f.meta["hand"] = arm.HandMeta();
  return f;
}

std::string StereoStepText(const std::string& cloth_id, const Condition& condition) {
  return cloth_id + ": stereo pair, light " + condition.light_source + " at " +
         LuxLabel(condition.lux) + " lx";
}

CaptureSummary RunCaptureSession(const CaptureSessionSpec& spec, const std::string& out_dir,
                                 std::istream& in, std::ostream& out) {
  if (!spec.model_condition) throw InputError(out_dir, "the session has no model_condition");
  const Condition model_condition = *spec.model_condition;
  const StereoRig rig = LoadRig(spec.rig_path);
  const ModelCamera model_camera_calibration = LoadModelCamera(spec.model_camera_path);
  DatasetRecorder recorder(out_dir, spec.description, "photomodel capture", rig,
                           model_camera_calibration);
  if (recorder.Continued())
    out << "continuing " << out_dir << ": " << recorder.Manifest().frames.size()
        << " frames already captured\n";
  recorder.Save();

  const SessionArm arm(spec.arm);
  CaptureSummary summary;
  std::unique_ptr<SingleCamera> model_camera;
  std::unique_ptr<LiveFrameSource> stereo;
  const auto fail = [&](const std::exception& e) {
    recorder.Save();
    throw InputError(out_dir, std::string(e.what()) + "; the partial dataset (" +
                                  std::to_string(recorder.Manifest().frames.size()) +
                                  " frames) is valid: run the session again to continue");
  };
  for (const std::string& cloth : spec.cloths) {
    if (!recorder.FindModelImages(cloth, model_condition)) {
      try {
        if (!model_camera)
          model_camera =
              std::make_unique<SingleCamera>(spec.model, spec.model_settings, "model camera");
        recorder.RecordModelImages(
            cloth, model_condition,
            CaptureModelImages(*model_camera, cloth, model_condition, spec.prompt, in, out));
      } catch (const InputError& e) {
        fail(e);
      }
      ++summary.model_images_written;
    }
    recorder.AddCloth(cloth);
    recorder.Save();

    for (const SessionCondition& c : spec.conditions) {
      std::vector<int> missing;
      for (int r = 0; r < spec.repeats; ++r) {
        ++summary.frames_total;
        if (recorder.FindFrame(FrameKey{cloth, c.condition, r})) {
          ++summary.frames_already_present;
        } else {
          missing.push_back(r);
        }
      }
      if (missing.empty()) continue;
      try {
        if (!stereo)
          stereo = std::make_unique<LiveFrameSource>(
              std::make_unique<StereoCapture>(spec.StereoOptions()), rig, model_camera_calibration,
              SessionKeys(spec));
        OperatorStep(StereoStepText(cloth, c.condition), spec.prompt, in, out);
        const std::optional<double> lux = AskLux(c, spec.prompt, in, out);
        for (int r : missing) {
          const StereoFrame frame = stereo->LoadFrame(FrameKey{cloth, c.condition, r});
          recorder.RecordFrame(CapturedFrameEntry(frame, lux, arm), frame.left_rgb,
                               frame.right_rgb);
          ++summary.frames_written;
        }
      } catch (const InputError& e) {
        fail(e);
      }
    }
  }
  recorder.Save();
  return summary;
}

}  // namespace photomodel
