// `--live LEFT,RIGHT`: live stereo sources on the command line (hw/camera), shared by the
// commands that accept them.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "apps/photomodel/cli_common.h"
#include "hw/camera/stereo_capture.h"

namespace photomodel::cli {

// "LEFT,RIGHT", or "LEFT,,RIGHT" when a GStreamer pipeline contains commas.
std::pair<std::string, std::string> SplitLiveSpec(const std::string& text);
// The capture options of the two sources --live's value names (errors name --live), and a
// capture with them.
StereoCaptureOptions LiveCaptureOptions(const std::string& live);
std::unique_ptr<StereoCapture> OpenLiveCapture(const std::string& live);
// --model, --rig and one pair grabbed through a LiveFrameSource over `live` (--live's value).
StereoInputs LoadLiveStereoInputs(const StereoPaths& paths, const std::string& live);

}  // namespace photomodel::cli
