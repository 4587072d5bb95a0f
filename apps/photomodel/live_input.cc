#include "apps/photomodel/live_input.h"

#include <memory>

#include "engine/error.h"
#include "engine/synthetic_scene.h"
#include "hw/camera/live_frame_source.h"

namespace photomodel::cli {

std::pair<std::string, std::string> SplitLiveSpec(const std::string& text) {
  const auto double_comma = text.find(",,");
  size_t at = double_comma;
  size_t width = 2;
  if (double_comma == std::string::npos) {
    at = text.find(',');
    width = 1;
    if (at != std::string::npos && text.find(',', at + 1) != std::string::npos)
      at = std::string::npos;
  }
  if (at == std::string::npos || at == 0 || at + width >= text.size()) {
    throw InputError("--live", "\"" + text +
                                   "\": expected LEFT,RIGHT (or LEFT,,RIGHT when a "
                                   "pipeline contains commas)");
  }
  return {text.substr(0, at), text.substr(at + width)};
}

StereoCaptureOptions LiveCaptureOptions(const std::string& live) {
  const auto [left, right] = SplitLiveSpec(live);
  StereoCaptureOptions options;
  options.left = ParseVideoSourceSpec(left, "--live (left)");
  options.right = ParseVideoSourceSpec(right, "--live (right)");
  return options;
}

std::unique_ptr<StereoCapture> OpenLiveCapture(const std::string& live) {
  return std::make_unique<StereoCapture>(LiveCaptureOptions(live));
}

StereoInputs LoadLiveStereoInputs(const StereoPaths& paths, const std::string& live) {
  StereoInputs in;
  in.model = LoadModel(Required(paths.model, "--model"));
  in.rig = LoadRig(Required(paths.rig, "--rig"));
  LiveFrameSource source(OpenLiveCapture(live), in.rig, DefaultModelCamera());
  StereoFrame frame = source.LoadFrame(source.Keys().front());
  in.left_rgb = std::move(frame.left_rgb);
  in.right_rgb = std::move(frame.right_rgb);
  return in;
}

}  // namespace photomodel::cli
