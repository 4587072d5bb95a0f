// Pose <-> JSON: {"x_mm": .., "y_mm": .., "z_mm": .., "e1": .., "e2": .., "e3": ..}.
#pragma once

#include "engine/json_reader.h"
#include "engine/pose.h"

namespace photomodel {

Json PoseToJson(const Pose& pose);
// Validates (finite, |e| <= 1) and names the field on error.
Pose PoseFromJson(const JsonReader& reader);

}  // namespace photomodel
