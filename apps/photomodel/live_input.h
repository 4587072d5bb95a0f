// `--live LEFT,RIGHT`: live stereo sources on the command line (hw/camera), shared by the
// commands that accept them.
#pragma once

#include <string>
#include <utility>

#include "apps/photomodel/cli_common.h"

namespace photomodel::cli {

// "LEFT,RIGHT", or "LEFT,,RIGHT" when a GStreamer pipeline contains commas.
std::pair<std::string, std::string> SplitLiveSpec(const std::string& text);
// --model, --rig and one pair grabbed through a LiveFrameSource over `live` (--live's value).
StereoInputs LoadLiveStereoInputs(const StereoPaths& paths, const std::string& live);

}  // namespace photomodel::cli
