// Loading helpers shared by the subcommands.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "apps/photomodel/cli_args.h"
#include "engine/fitness_options.h"
#include "engine/optim/optimizer.h"
#include "engine/pose.h"

namespace photomodel::cli {

// "x,y,z,e1,e2,e3" (mm and quaternion vector part) -> Pose; InputError on bad text or |e| > 1.
Pose ParsePose(const std::string& text, const std::string& where);
// --fitness-options FILE (a JSON object of FitnessOptions fields), or the defaults.
FitnessOptions LoadFitnessOptions(const Args& args);
// --optimizer FILE ({"kind": "ga", ...}), or the paper's GA with the documented defaults.
std::unique_ptr<Optimizer> LoadOptimizer(const Args& args);
// --search FILE ({"x_mm": [lo, hi], ...}), or SearchSpace::PaperDefault().
SearchSpace LoadSearchSpace(const Args& args);
// Writes text to a file or, for "-", to stdout; InputError if the file cannot be written.
void WriteText(const std::string& path, const std::string& text);

// Common option specs.
OptionSpec FitnessOptionsSpec();
OptionSpec OptimizerSpec();
OptionSpec SearchSpec();

}  // namespace photomodel::cli

#include <opencv2/core.hpp>

#include "engine/photo_model.h"
#include "engine/stereo_rig.h"

namespace photomodel::cli {

// --model, --rig, --left, --right: loaded and checked against each other.
struct StereoInputs {
  PhotoModel model;
  StereoRig rig;
  cv::Mat left_rgb, right_rgb;
};
StereoInputs LoadStereoInputs(const Args& args);
std::vector<OptionSpec> StereoInputSpecs();

}  // namespace photomodel::cli
