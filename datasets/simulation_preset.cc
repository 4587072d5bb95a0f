#include "datasets/simulation_preset.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "datasets/data_path.h"
#include "engine/error.h"

namespace photomodel {
namespace {

std::string PresetDirectory() { return DataRoot() + "/datasets/presets"; }

bool ValidPresetName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  }) && name.find("..") == std::string::npos;
}

}  // namespace

std::vector<std::string> SimulationPresetNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(PresetDirectory(), ec))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

SimulationPreset LoadSimulationPreset(const std::string& name, const std::string& where) {
  const std::vector<std::string> names = SimulationPresetNames();
  if (!ValidPresetName(name) || std::find(names.begin(), names.end(), name) == names.end()) {
    std::string message = "unknown simulation preset \"" + name + "\"";
    if (auto near = NearestName(name, names)) message += " (did you mean \"" + *near + "\"?)";
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError(where, message + "; the presets are the files of " + PresetDirectory() +
                                ": " + (list.empty() ? "none" : list));
  }
  SimulationPreset preset;
  preset.name = name;
  preset.path = PresetDirectory() + "/" + name + ".json";
  const Json json = ReadJsonFile(preset.path);
  const JsonReader r(json, preset.path);
  r.RequireObject();
  r.RejectUnknownKeys({"description", "provenance", "simulate"});
  preset.description = r.String("description");
  if (!r.Has("provenance") || !r.json()["provenance"].is_object())
    r.Fail("provenance", "expected an object saying how the values were obtained");
  preset.provenance = r.json()["provenance"];
  if (!r.Has("simulate") || !r.json()["simulate"].is_object())
    r.Fail("simulate", "expected an object with the keys of a simulate object");
  preset.simulate = r.json()["simulate"];
  if (preset.simulate.contains("preset"))
    r.Fail("simulate.preset", "a preset cannot name another preset");
  return preset;
}

Json MergeJsonObjects(const Json& base, const Json& overrides) {
  if (!base.is_object() || !overrides.is_object()) return overrides;
  Json out = base;
  for (const auto& item : overrides.items())
    out[item.key()] = out.contains(item.key()) ? MergeJsonObjects(out[item.key()], item.value())
                                               : item.value();
  return out;
}

}  // namespace photomodel
