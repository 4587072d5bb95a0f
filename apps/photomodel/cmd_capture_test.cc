// photomodel capture-test: open a live stereo pair, grab N paired frames, print timestamps, skew
// and the camera settings as read back, optionally save the frames.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/photomodel/commands.h"
#include "apps/photomodel/live_input.h"
#include "datasets/image_io.h"
#include "engine/error.h"
#include "hw/camera/stereo_capture.h"

namespace photomodel::cli {
namespace {

struct CaptureTestArgs {
  std::string live;
  std::optional<long long> frames, warmup;
  std::optional<std::string> left_settings, right_settings, save;
  bool json = false;
};

CameraSettings LoadSettings(const std::optional<std::string>& path) {
  if (!path) return {};
  const Json json = ReadJsonFile(*path);
  return CameraSettingsFromJson(JsonReader(json, *path));
}

int CaptureTest(const CaptureTestArgs& args) {
  StereoCaptureOptions options = LiveCaptureOptions(args.live);
  options.left_settings = LoadSettings(args.left_settings);
  options.right_settings = LoadSettings(args.right_settings);
  options.warmup_frames = static_cast<int>(args.warmup.value_or(0));
  const long frames = static_cast<long>(args.frames.value_or(5));
  const bool json_out = args.json;
  std::string save_dir;
  if (args.save) {
    save_dir = *args.save;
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
  return kExitOk;
}

}  // namespace

Command AddCaptureTestCommand(CLI::App& parent) {
  CLI::App* cmd =
      parent.add_subcommand("capture-test", "grab paired frames from live sources");
  cmd->footer(
      "Opens two live sources as a stereo pair, grabs paired frames (grab both, then retrieve) "
      "and prints their timestamps, the skew between the two and the camera settings as the "
      "backends read them back. Sources: v4l2:N or /dev/videoN, gst:PIPELINE (ending in "
      "appsink), images:left_%02d.png, file:VIDEO (see hw/README.md).");
  auto a = std::make_shared<CaptureTestArgs>();
  cmd->add_option("--live", a->live, "the two sources (LEFT,,RIGHT if a pipeline contains commas)")
      ->type_name("LEFT,RIGHT")
      ->required();
  AddInteger(*cmd, "--frames", a->frames, 1, 1000000, "pairs to grab (default 5)");
  AddInteger(*cmd, "--warmup", a->warmup, 0, 1000000, "pairs to drop first (default 0)");
  AddInputFile(*cmd, "--left-settings", a->left_settings, InputKind::kJson,
               "camera settings JSON for the left camera (hw/README.md)");
  AddInputFile(*cmd, "--right-settings", a->right_settings, InputKind::kJson,
               "camera settings JSON for the right camera");
  cmd->add_option("--save", a->save, "write the pairs as DIR/left_NN.png, DIR/right_NN.png")
      ->type_name("DIR");
  AddJson(*cmd, a->json, "print the settings and per-pair metadata as JSON");
  return {cmd, [a] { return CaptureTest(*a); }};
}

}  // namespace photomodel::cli
