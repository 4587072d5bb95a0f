// A capture session (`photomodel capture SESSION.json --out DATASET`): for each cloth the model
// camera's background and cloth images, then stereo pairs at each light source and lux level
// (the lux-meter reading from the session file or typed at the prompt), the hand pose recorded
// when an arm is configured; written in the standard dataset format (datasets/dataset_manifest.h).
// The manifest is rewritten atomically after every image pair, so an interrupt or a lost camera
// leaves a valid partial dataset, and running the session again continues where it stopped.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "engine/frame_source.h"
#include "hw/camera/camera_settings.h"
#include "hw/camera/video_source_spec.h"
#include "hw/pa10/pa10_config.h"

namespace photomodel {

struct SessionCondition {
  Condition condition;                 // light source and nominal lux
  std::optional<double> measured_lux;  // the lux meter's reading, if known in advance
};

struct CaptureSessionSpec {
  std::string description;
  VideoSourceSpec left, right, model;  // stereo pair and the model camera
  CameraSettings left_settings, right_settings, model_settings;
  std::string rig_path, model_camera_path;  // calibrations, copied into the dataset
  std::vector<std::string> cloths;
  Condition model_condition;  // the lighting the model images are taken under
  std::vector<SessionCondition> conditions;
  int repeats = 1;
  int warmup_frames = 0;                      // pairs dropped after opening the stereo pair
  bool prompt = true;                         // wait for Enter (and ask for lux) between steps
  std::string arm = "none";                   // "none", "simulated" or "arcnet:IFACE"
  std::optional<JointVector> arm_joints_rad;  // observation pose to move to before capturing
  std::string pa10_config_path;               // optional PA10 JSON
  double arm_speed_fraction = 0.2;
};

// Reads and validates a session file (format in hw/README.md); relative paths are resolved
// against the session file's folder. Throws InputError naming the file and field.
CaptureSessionSpec LoadCaptureSession(const std::string& path);

struct CaptureSummary {
  int model_images_written = 0;  // pairs (background + cloth)
  int frames_written = 0;
  int frames_already_present = 0;  // from an earlier, interrupted run
  int frames_total = 0;
};

// Runs the session into `out_dir`, prompting on `out` and reading answers from `in`. Throws
// InputError (after saving what was captured) when a camera or the arm fails.
CaptureSummary RunCaptureSession(const CaptureSessionSpec& spec, const std::string& out_dir,
                                 std::istream& in, std::ostream& out);

}  // namespace photomodel
