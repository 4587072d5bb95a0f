#include "datasets/simulation_settings.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "datasets/cloth_spec.h"
#include "datasets/json_array.h"
#include "datasets/simulation_preset.h"
#include "engine/error.h"
#include "engine/pose_json.h"
#include "engine/synthetic_scene.h"

namespace photomodel {
namespace {

std::map<std::string, LightSpec> PredefinedLights() {
  LightSpec fluorescent;
  fluorescent.spd = "FL11";
  fluorescent.flicker.enabled = true;
  LightSpec led;
  led.spd = "LED-B3";
  return {{"fluorescent", fluorescent}, {"led", led}};
}

std::vector<std::string> StringArray(const JsonReader& r, const std::string& key) {
  const JsonReader a = internal::ArrayMember(r, key);
  std::vector<std::string> out;
  for (size_t i = 0; i < a.ArraySize(); ++i) {
    const JsonReader e = a.Element(i);
    if (!e.json().is_string()) e.Fail("", "expected a string");
    out.push_back(e.json().get<std::string>());
  }
  return out;
}

Condition ConditionFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"light_source", "lux"});
  Condition c{r.String("light_source"), r.Number("lux")};
  ValidateLux(c.lux, r.Where("lux"));
  return c;
}

SimulationSettings ParseSettings(const JsonReader& r, const std::string& base_dir);

}  // namespace

std::string AmbientSpec::SpdName() const {
  if (spd != "daylight") return spd;
  return "daylight:" + NumberText(cct_k);
}

void ValidateLux(double lux, const std::string& where) {
  if (!(lux > 0 && lux <= 200000))
    throw InputError(
        where, "expected an illuminance in lux, > 0 and <= 200000, got " + std::to_string(lux));
}

std::map<std::string, LightSpec> SimulationSettings::ResolvedLights() const {
  std::map<std::string, LightSpec> out = PredefinedLights();
  for (const auto& [name, spec] : lights) out[name] = spec;
  return out;
}

std::vector<Condition> SimulationSettings::ResolvedModelConditions() const {
  if (!model_conditions.empty()) return model_conditions;
  std::vector<Condition> out;
  for (const auto& l : light_sources)
    for (double x : lux) out.push_back(Condition{l, x});
  // The experiments' default model reference (fluorescent, 700 lx) is always there.
  const Condition reference{"fluorescent", 700.0};
  if (std::find(out.begin(), out.end(), reference) == out.end()) out.push_back(reference);
  return out;
}

std::vector<FrameKey> SimulationSettings::Keys() const {
  std::vector<FrameKey> keys;
  const std::vector<std::string> ids = cloths.empty() ? CatalogClothIds() : cloths;
  for (const auto& cloth : ids)
    for (const auto& l : light_sources)
      for (double x : lux)
        for (int r = 0; r < repeats; ++r) keys.push_back(FrameKey{cloth, Condition{l, x}, r});
  return keys;
}

void CheckOnePushLights(const SimulationSettings& s, const JsonReader& where) {
  const auto lights = s.ResolvedLights();
  for (const std::string key : {"camera", "model_camera_settings"}) {
    const SimCameraSettings& c = key == "camera" ? s.camera : s.model_camera_settings;
    if (c.white_balance != WhiteBalanceMode::kOnePush || c.one_push_light == kOnePushEachLamp ||
        lights.count(c.one_push_light))
      continue;
    std::string names;
    for (const auto& [name, spec] : lights) names.append(names.empty() ? "" : ", ").append(name);
    where.Fail(key + ".white_balance.one_push.light_source",
               "unknown light source \"" + c.one_push_light +
                   "\": expected a light of this simulation (" + names + ") or \"" +
                   kOnePushEachLamp + "\" (pushed again under each lamp)");
  }
}

SimulationSettings SimulationSettingsFromJson(const JsonReader& r, const std::string& base_dir) {
  if (!r.json().is_object() || !r.Has("preset")) return ParseSettings(r, base_dir);
  const SimulationPreset preset = LoadSimulationPreset(r.String("preset"), r.Where("preset"));
  // The preset's own keys are checked on their own first, so that their errors name its file.
  ParseSettings(JsonReader(preset.simulate, preset.path, "simulate"), base_dir);
  Json overrides = r.json();
  overrides.erase("preset");
  const Json merged = MergeJsonObjects(preset.simulate, overrides);
  // Errors in the merged object are the overrides': name the spec they came from.
  const std::string path = r.PathOf(""), where = r.Where("");
  const std::string source = path.empty() ? where : where.substr(0, where.size() - path.size() - 2);
  SimulationSettings s = ParseSettings(JsonReader(merged, source, path), base_dir);
  s.preset = preset.name;
  return s;
}

namespace {

SimulationSettings ParseSettings(const JsonReader& r, const std::string& base_dir) {
  // An experiment spec given where a simulation spec belongs: say so, instead of listing this
  // format's keys once for each of the experiment's.
  if (r.json().is_object() && r.json().contains("dataset") &&
      (r.json().contains("conditions") || r.json().contains("optimizer") || r.json().contains("trials")))
    throw InputError(r.Where(), "this is an experiment spec (it has \"dataset\"): run it with "
                                "`photomodel run`; `photomodel simulate` takes a simulation spec, "
                                "the object under an experiment's dataset.simulate (datasets/README.md)");
  r.RejectUnknownKeys({"seed", "cloths", "light_sources", "lux", "repeats", "model_conditions",
                       "lights", "camera", "model_camera_settings", "rig", "model_camera",
                       "background_rgb", "observation_pose", "pose_jitter", "wrinkles",
                       "light_tilt_deg", "ground_truth", "preset", "deformation", "ambient", "replacement"});
  SimulationSettings s;
  s.base_dir = base_dir;
  s.observation_pose = ObservationPose();
  if (r.Has("seed")) {
    const Json& j = r.json()["seed"];
    if (!j.is_number_integer() || j.get<int64_t>() < 0)
      r.Fail("seed", "expected a non-negative integer");
    s.seed = j.get<uint64_t>();
  }
  if (r.Has("cloths")) {
    s.cloths = StringArray(r, "cloths");
    if (s.cloths.empty()) r.Fail("cloths", "expected at least one cloth");
  }
  if (r.Has("light_sources")) {
    s.light_sources = StringArray(r, "light_sources");
    if (s.light_sources.empty()) r.Fail("light_sources", "expected at least one light source");
  }
  if (r.Has("lux")) {
    s.lux = r.NumberArray("lux");
    if (s.lux.empty()) r.Fail("lux", "expected at least one illuminance");
    for (size_t i = 0; i < s.lux.size(); ++i)
      ValidateLux(s.lux[i], r.Where("lux") + "[" + std::to_string(i) + "]");
  }
  s.repeats = r.IntegerIn("repeats", 1, 10000, s.repeats);
  if (r.Has("model_conditions")) {
    const JsonReader a = internal::ArrayMember(r, "model_conditions");
    for (size_t i = 0; i < a.ArraySize(); ++i)
      s.model_conditions.push_back(ConditionFromJson(a.Element(i)));
  }
  if (r.Has("lights")) {
    const JsonReader lights = r.Child("lights");
    lights.RequireObject();
    const auto predefined = PredefinedLights();
    for (const auto& item : lights.json().items()) {
      const JsonReader l = lights.Child(item.key());
      l.RejectUnknownKeys({"spd", "flicker"});
      LightSpec spec = predefined.count(item.key()) ? predefined.at(item.key()) : LightSpec{};
      spec.spd = l.String("spd", spec.spd);
      if (spec.spd.empty()) l.Fail("spd", "expected an SPD name (e.g. FL2, LED-B3) or a CSV path");
      if (l.Has("flicker")) {
        const JsonReader f = l.Child("flicker");
        f.RejectUnknownKeys({"enabled", "frequency_hz", "depth"});
        spec.flicker.enabled = f.Bool("enabled", true);
        spec.flicker.frequency_hz =
            f.NumberIn("frequency_hz", 1, 100000, spec.flicker.frequency_hz);
        spec.flicker.depth = f.NumberIn("depth", 0, 1, spec.flicker.depth);
      }
      s.lights[item.key()] = spec;
    }
  }
  // Every light source used must be known.
  const auto resolved = s.ResolvedLights();
  auto check_light = [&](const std::string& name, const std::string& where) {
    if (resolved.count(name)) return;
    std::vector<std::string> names;
    for (const auto& [n, spec] : resolved) names.push_back(n);
    std::string message = "unknown light source \"" + name + "\"";
    if (auto near = NearestName(name, names)) message += " (did you mean \"" + *near + "\"?)";
    throw InputError(where,
                     message + "; define it under \"lights\": {\"" + name + "\": {\"spd\": ...}}");
  };
  for (const auto& l : s.light_sources) check_light(l, r.Where("light_sources"));
  for (const auto& c : s.model_conditions) check_light(c.light_source, r.Where("model_conditions"));
  if (r.Has("camera")) s.camera = SimCameraSettingsFromJson(r.Child("camera"));
  s.model_camera_settings = r.Has("model_camera_settings")
                                ? SimCameraSettingsFromJson(r.Child("model_camera_settings"))
                                : s.camera;
  CheckOnePushLights(s, r);
  auto resolve = [&](const std::string& path) {
    if (path.empty() || base_dir.empty() || !std::filesystem::path(path).is_relative()) return path;
    return (std::filesystem::path(base_dir) / path).string();
  };
  s.rig_path = resolve(r.String("rig", ""));
  s.model_camera_path = resolve(r.String("model_camera", ""));
  if (r.Has("background_rgb")) {
    const std::vector<double> v = r.NumberArray("background_rgb", 3);
    for (int c = 0; c < 3; ++c) {
      if (!(v[c] >= 0 && v[c] <= 255)) r.Fail("background_rgb", "expected three sRGB values 0-255");
      s.background_rgb[c] = static_cast<uint8_t>(v[c] + 0.5);
    }
  }
  if (r.Has("observation_pose")) s.observation_pose = PoseFromJson(r.Child("observation_pose"));
  if (r.Has("pose_jitter")) {
    const JsonReader j = r.Child("pose_jitter");
    j.RejectUnknownKeys({"translation_mm", "rotation_deg"});
    s.jitter_translation_mm = j.NumberIn("translation_mm", 0, 200, 0.0);
    s.jitter_rotation_deg = j.NumberIn("rotation_deg", 0, 180, 0.0);
  }
  if (r.Has("wrinkles")) {
    const JsonReader w = r.Child("wrinkles");
    w.RejectUnknownKeys({"amplitude_mm", "wavelength_mm"});
    s.wrinkle_amplitude_mm = w.NumberIn("amplitude_mm", 0, 50, s.wrinkle_amplitude_mm);
    s.wrinkle_wavelength_mm = w.NumberIn("wavelength_mm", 5, 2000, s.wrinkle_wavelength_mm);
  }
  s.light_tilt_deg = r.NumberIn("light_tilt_deg", 0, 80, s.light_tilt_deg);
  s.ground_truth = r.Bool("ground_truth", s.ground_truth);
  if (r.Has("deformation")) {
    const JsonReader d = r.Child("deformation");
    d.RejectUnknownKeys({"rms_mm", "wavelength_mm"});
    s.deformation.rms_mm = d.NumberIn("rms_mm", 0, 100, s.deformation.rms_mm);
    s.deformation.wavelength_mm = d.NumberIn("wavelength_mm", 50, 5000, s.deformation.wavelength_mm);
  }
  if (r.Has("replacement")) {
    const std::string v = r.String("replacement");
    if (v != "per_repeat" && v != "per_frame")
      r.Fail("replacement", "expected \"per_repeat\" or \"per_frame\", got \"" + v + "\"");
    s.replace_per_frame = v == "per_frame";
  }
  if (r.Has("ambient")) {
    const JsonReader a = r.Child("ambient");
    a.RejectUnknownKeys({"lux", "spd", "cct_k", "spread"});
    s.ambient.lux = a.NumberIn("lux", 0, 200000, s.ambient.lux);
    s.ambient.spd = a.String("spd", s.ambient.spd);
    s.ambient.cct_k = a.NumberIn("cct_k", 4000, 25000, s.ambient.cct_k);
    s.ambient.spread = a.NumberIn("spread", 0, 2, s.ambient.spread);
    if (s.ambient.spd.empty()) a.Fail("spd", "expected \"daylight\", an SPD name or a CSV path");
  }
  return s;
}

}  // namespace

Json SimulationSettingsToJson(const SimulationSettings& s) {
  Json lights = Json::object();
  for (const auto& [name, spec] : s.ResolvedLights())
    lights[name] = {{"spd", spec.spd},
                    {"flicker",
                     {{"enabled", spec.flicker.enabled},
                      {"frequency_hz", spec.flicker.frequency_hz},
                      {"depth", spec.flicker.depth}}}};
  Json model_conditions = Json::array();
  for (const auto& c : s.ResolvedModelConditions())
    model_conditions.push_back({{"light_source", c.light_source}, {"lux", c.lux}});
  Json out = {
      {"seed", s.seed},
      {"cloths", s.cloths.empty() ? CatalogClothIds() : s.cloths},
      {"light_sources", s.light_sources},
      {"lux", s.lux},
      {"repeats", s.repeats},
      {"model_conditions", model_conditions},
      {"lights", lights},
      {"camera", SimCameraSettingsToJson(s.camera)},
      {"model_camera_settings", SimCameraSettingsToJson(s.model_camera_settings)},
      {"background_rgb", {s.background_rgb[0], s.background_rgb[1], s.background_rgb[2]}},
      {"observation_pose", PoseToJson(s.observation_pose)},
      {"pose_jitter",
       {{"translation_mm", s.jitter_translation_mm}, {"rotation_deg", s.jitter_rotation_deg}}},
      {"wrinkles",
       {{"amplitude_mm", s.wrinkle_amplitude_mm}, {"wavelength_mm", s.wrinkle_wavelength_mm}}},
      {"light_tilt_deg", s.light_tilt_deg},
      {"ground_truth", s.ground_truth},
      {"deformation",
       {{"rms_mm", s.deformation.rms_mm}, {"wavelength_mm", s.deformation.wavelength_mm}}},
      {"replacement", s.replace_per_frame ? "per_frame" : "per_repeat"},
      {"ambient",
       {{"lux", s.ambient.lux},
        {"spd", s.ambient.spd},
        {"cct_k", s.ambient.cct_k},
        {"spread", s.ambient.spread}}}};
  if (!s.preset.empty()) out["preset"] = s.preset;
  if (!s.rig_path.empty()) out["rig"] = s.rig_path;
  if (!s.model_camera_path.empty()) out["model_camera"] = s.model_camera_path;
  return out;
}

}  // namespace photomodel
