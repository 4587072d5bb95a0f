// Loading helpers shared by the subcommands: the files their options name, read and checked.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "apps/photomodel/cli_options.h"
#include "engine/fitness_options.h"
#include "engine/optim/optimizer.h"
#include "engine/photo_model.h"
#include "engine/pose.h"
#include "engine/stereo_rig.h"

namespace photomodel::cli {

// "x,y,z,e1,e2,e3" (mm and quaternion vector part, decimal numbers only) -> Pose; InputError on
// bad text or |e| > 1.
Pose ParsePose(const std::string& text, const std::string& where);
// --fitness-options FILE (a JSON object of FitnessOptions fields), or the defaults.
FitnessOptions LoadFitnessOptions(const std::optional<std::string>& path);
// --optimizer FILE ({"kind": "ga", ...}), or the paper's GA with the documented defaults.
std::unique_ptr<Optimizer> LoadOptimizer(const std::optional<std::string>& path);
// --search FILE ({"x_mm": [lo, hi], ...}), or SearchSpace::PaperDefault().
SearchSpace LoadSearchSpace(const std::optional<std::string>& path);
// Writes text to a file or, for "-", to stdout; InputError if the file cannot be written.
void WriteText(const std::string& path, const std::string& text);

// --model, --rig, --left, --right: loaded and checked against each other; InputError naming the
// first option missing.
struct StereoInputs {
  PhotoModel model;
  StereoRig rig;
  cv::Mat left_rgb, right_rgb;
};
// Without `need_model`, a missing --model leaves `model` empty for the caller to make.
StereoInputs LoadStereoInputs(const StereoPaths& paths, bool need_model = true);
// The value of an option the handler needs although CLI11 could not require it (it depends on
// other options): InputError "missing required option --left" otherwise.
const std::string& Required(const std::optional<std::string>& value, const std::string& option);

}  // namespace photomodel::cli
