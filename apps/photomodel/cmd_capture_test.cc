// photomodel capture-test: open a live stereo pair, grab N paired frames, print timestamps, skew
// and the camera settings as read back, optionally save the frames.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/commands.h"
#include "apps/photomodel/live_input.h"
#include "datasets/image_io.h"
#include "engine/error.h"
#include "hw/camera/stereo_capture.h"

namespace photomodel::cli {
namespace {

CameraSettings LoadSettings(const Args& args, const std::string& name) {
  if (!args.Has(name)) return {};
  const std::string path = args.Get(name);
  const Json json = ReadJsonFile(path);
  return CameraSettingsFromJson(JsonReader(json, path));
}

}  // namespace

int RunCaptureTest(int argc, char** argv) {
  Args args("capture-test",
            "Open two live sources as a stereo pair, grab paired frames (grab both, then retrieve) "
            "and print their timestamps, the skew between the two and the camera settings as the "
            "backends read them back.\nSources: v4l2:N or /dev/videoN, gst:PIPELINE (ending in "
            "appsink), images:left_%02d.png, file:VIDEO (see hw/README.md).",
            {{"live", "LEFT,RIGHT", "the two sources (LEFT,,RIGHT if a pipeline contains commas)"},
             {"frames", "N", "pairs to grab (default 5)"},
             {"warmup", "N", "pairs to drop first (default 0)"},
             {"left-settings", "FILE", "camera settings JSON for the left camera (hw/README.md)"},
             {"right-settings", "FILE", "camera settings JSON for the right camera"},
             {"save", "DIR", "write the pairs as DIR/left_NN.png, DIR/right_NN.png"},
             {"json", "", "print the settings and per-pair metadata as JSON"}},
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  const auto [left, right] = SplitLiveSpec(args.Get("live"));
  StereoCaptureOptions options;
  options.left = ParseVideoSourceSpec(left, "--live (left)");
  options.right = ParseVideoSourceSpec(right, "--live (right)");
  options.left_settings = LoadSettings(args, "left-settings");
  options.right_settings = LoadSettings(args, "right-settings");
  options.warmup_frames = static_cast<int>(args.GetInt("warmup", 0));
  const long frames = args.GetInt("frames", 5);
  if (frames < 1 || options.warmup_frames < 0)
    throw InputError("--frames/--warmup", "expected --frames >= 1, --warmup >= 0");
  const bool json_out = args.Has("json");
  std::string save_dir;
  if (args.Has("save")) {
    save_dir = args.Get("save");
    std::filesystem::create_directories(save_dir);
  }
  StereoCapture capture(options);
  Json pairs = Json::array();
  if (!json_out) std::printf("%s\n", capture.Describe().c_str());
  int64_t max_skew_us = 0;
  for (long i = 0; i < frames; ++i) {
    const StereoGrab g = capture.Grab();
    max_skew_us = std::max(max_skew_us, g.skew_us);
    if (json_out) {
      pairs.push_back(StereoGrabMetaToJson(g));
    } else {
      std::printf("pair %3lld  %dx%d  left %10.3f ms  right %10.3f ms  skew %8.3f ms\n",
                  static_cast<long long>(g.index), g.left_rgb.cols, g.left_rgb.rows,
                  g.left_grab_us / 1000.0, g.right_grab_us / 1000.0, g.skew_us / 1000.0);
    }
    if (!save_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof(name), "left_%02ld.png", i);
      WriteImage(save_dir + "/" + name, g.left_rgb);
      std::snprintf(name, sizeof(name), "right_%02ld.png", i);
      WriteImage(save_dir + "/" + name, g.right_rgb);
    }
  }
  if (json_out) {
    std::cout << Json{{"cameras", capture.SettingsJson()}, {"pairs", pairs}}.dump(2) << "\n";
  } else {
    std::printf("max skew %.3f ms over %ld pairs\n", max_skew_us / 1000.0, frames);
    std::printf("settings (read back): %s\n", capture.SettingsJson().dump().c_str());
  }
  return 0;
}

}  // namespace photomodel::cli
