// The fitted lab as a simulation preset (the format of datasets/presets/<name>.json):
//   {"description": str,
//    "provenance": {fitted parameters with their bounds and sources, fit and held-out distances,
//                   the command, seed, date, program version},
//    "simulate": {the settings: the start settings with the fitted keys written in}}
#pragma once

#include <string>

#include "labfit/lab_fit.h"

namespace photomodel {

struct PresetProvenanceFacts {
  std::string command;  // the command line that produced it
  std::string date;     // ISO 8601 UTC
};

Json LabPresetJson(const LabFitInput& input, const LabFitResult& result,
                   const std::string& description, const PresetProvenanceFacts& facts);

// Reads a preset back: the three keys, a string description, an object provenance, and a
// "simulate" object the simulator accepts (InputError naming the file and field otherwise).
// Returns its "simulate" object.
Json ReadLabPresetSimulate(const Json& preset, const std::string& source, const std::string& base_dir);

}  // namespace photomodel
