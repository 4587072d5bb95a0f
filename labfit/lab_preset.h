// The fitted lab as a simulation preset (the format of datasets/presets/<name>.json, read by
// datasets/simulation_preset.h LoadSimulationPreset):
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

}  // namespace photomodel
