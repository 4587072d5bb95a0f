// Opens the frame source an experiment spec names:
//   {"path": "DIR"}            a dataset directory (relative to `base_dir`), validated up front
//   {"simulate": {...}}        the simulator with those settings (datasets/simulation_settings.h)
// Unknown keys are rejected with the nearest valid name; errors name the spec's file and field.
#pragma once

#include <memory>
#include <string>

#include "engine/frame_source.h"
#include "engine/json_reader.h"

namespace photomodel {

std::unique_ptr<FrameSource> OpenFrameSource(const JsonReader& dataset_spec,
                                             const std::string& base_dir);

}  // namespace photomodel
