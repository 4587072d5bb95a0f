// Simulation presets: a named lab in datasets/presets/<name>.json, used as
// "simulate": {"preset": "paper_lab", ...overrides}. The file is
//   {"description": str, "provenance": {free-form: how the values were obtained},
//    "simulate": {the keys of a simulate object, no "preset"}}
// The overrides are merged over the preset's "simulate" object (objects key by key, recursively;
// anything else replaces), then read as any simulate object. Documented in datasets/README.md
// ("Presets").
#pragma once

#include <string>
#include <vector>

#include "engine/json_reader.h"

namespace photomodel {

struct SimulationPreset {
  std::string name;
  std::string path;
  std::string description;
  Json provenance;
  Json simulate;
};

// Names of the presets shipped in datasets/presets (sorted).
std::vector<std::string> SimulationPresetNames();
// Loads and checks the format of datasets/presets/<name>.json (not the simulate keys themselves:
// SimulationSettingsFromJson does that, naming the file). `where` names the "preset" field.
SimulationPreset LoadSimulationPreset(const std::string& name, const std::string& where);
// `overrides` merged over `base`: objects key by key (recursively), anything else replaced.
Json MergeJsonObjects(const Json& base, const Json& overrides);

}  // namespace photomodel
