// What lab a run's simulated frames came from, for the report's Run section: the preset the spec
// named (datasets/presets/<name>.json), its description, and for a preset written by
// `photomodel fit-lab` what was fitted, with what objective, and how close it came to the measured
// table on the cells it saw and on those it did not (issue 15 item 7; docs/lab_fit.md).
#pragma once

#include <string>
#include <vector>

#include "engine/json_reader.h"

namespace photomodel {

// Report lines (Markdown) for a run's resolved spec; none when its dataset is not simulated. The
// preset is read from this checkout's datasets/presets, which the lines say.
std::vector<std::string> SimulatedLabFacts(const Json& resolved_spec);

// The lines for one preset file's content ({"description", "provenance", "simulate"}).
std::vector<std::string> PresetFacts(const std::string& name, const std::string& description,
                                     const Json& provenance);

}  // namespace photomodel
