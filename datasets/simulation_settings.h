// The settings of the stereo simulator: which frames (cloths x light sources x lux x repeats), the
// light sources' spectra, both cameras, the scene (background sheet, pose, jitter, wrinkles,
// lamp direction) and the seed. Read from the "simulate" object of a dataset spec or from the
// SPEC.json of `photomodel simulate`; unknown keys are rejected with the nearest valid name.
// Format documented in datasets/README.md ("Simulation spec").
#pragma once

#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "datasets/camera_model.h"
#include "datasets/lab_deformation.h"
#include "engine/frame_source.h"
#include "engine/pose.h"

namespace photomodel {

struct FlickerSpec {
  bool enabled = false;
  double frequency_hz = 120.0;  // twice the mains frequency (60 Hz in western Japan)
  double depth = 0.2;           // peak relative modulation of the light output
};

struct LightSpec {
  std::string spd;  // built-in SPD name or CSV path (see datasets/illuminant.h)
  FlickerSpec flicker;
};

// Light in the room besides the test lamp (daylight through the window the paper mentions, room
// light): diffuse, unflickering. The frame's lux is what a lux meter at the cloth reads of the
// total, so the lamp is dimmed to (lux - ambient); the lamp is off if the ambient alone exceeds it.
struct AmbientSpec {
  double lux = 0.0;              // mean ambient illuminance on the cloth (0: a dark room)
  std::string spd = "daylight";  // "daylight" (CIE daylight at cct_k) or any SPD name / CSV
  double cct_k = 6500.0;         // for "daylight": correlated colour temperature, 4000-25000 K
  double spread = 0.0;           // relative sd (log-normal) of its level from frame to frame
  // The SPD text LoadIlluminant understands ("daylight:6500" for the daylight default).
  std::string SpdName() const;
};

struct SimulationSettings {
  uint64_t seed = 1;
  std::vector<std::string> cloths;  // catalog ids or cloth JSON paths; default No.1..No.12
  std::vector<std::string> light_sources{"fluorescent", "led"};
  std::vector<double> lux{100, 400, 700, 1000, 1300};
  int repeats = 1;
  // Conditions under which model images are written; empty: every (light source, lux) of the frames
  // plus (fluorescent, 700 lx), the experiments' default model reference. (SimulatedFrameSource
  // renders model images for any condition on demand.)
  std::vector<Condition> model_conditions;
  // Light-source name -> spectrum and flicker. "fluorescent" (FL11, flicker on, 120 Hz, 20 %) and
  // "led" (LED-B3, no flicker) are predefined; entries here override or add names.
  std::map<std::string, LightSpec> lights;
  SimCameraSettings camera;                     // both stereo cameras
  SimCameraSettings model_camera_settings;      // the model camera (default: the same as `camera`)
  std::string rig_path;                         // stereo rig JSON; empty: DefaultRig()
  std::string model_camera_path;                // model camera JSON; empty: DefaultModelCamera()
  cv::Vec3b background_rgb{70, 140, 80};        // the sheet, sRGB (turned into a reflectance)
  Pose observation_pose{0, 0, 685.0, 0, 0, 0};  // hand_from_cloth (engine ObservationPose())
  double jitter_translation_mm = 0.0;   // per (cloth, repeat): uniform in +-value on x, y, z
  double jitter_rotation_deg = 0.0;     // per (cloth, repeat): uniform in-plane rotation +-value
  double wrinkle_amplitude_mm = 1.0;    // height of the mild wrinkles (0: perfectly flat)
  double wrinkle_wavelength_mm = 60.0;  // their typical wavelength
  double light_tilt_deg = 30.0;         // lamp direction from the table normal
  bool ground_truth = true;             // record the true pose with each frame
  DeformationSpec deformation;          // re-placement between the model photo and each frame
  // "replacement": false ("per_repeat"): one placement (jitter, wrinkles, deformation) per
  // (cloth, repeat), the cloth lying still while the light changes; true ("per_frame"): every
  // frame is laid down anew.
  bool replace_per_frame = false;
  AmbientSpec ambient;
  std::string preset;                   // the preset these settings started from ("": none)
  std::string base_dir;                 // for relative paths in the spec

  std::map<std::string, LightSpec> ResolvedLights() const;
  std::vector<Condition> ResolvedModelConditions() const;
  std::vector<FrameKey> Keys() const;
};

// `reader` is the settings object. `base_dir` resolves relative paths. A "preset" key loads
// datasets/presets/<name>.json and merges the other keys over it (datasets/simulation_preset.h).
SimulationSettings SimulationSettingsFromJson(const JsonReader& reader,
                                              const std::string& base_dir);
// Each one-pushed camera's push light is a light of `s` or kOnePushEachLamp; otherwise an
// InputError at `where` + "camera.white_balance.one_push.light_source" (or the model camera's).
// SimulationSettingsFromJson checks it; the simulator checks settings made in code.
void CheckOnePushLights(const SimulationSettings& s, const JsonReader& where);
Json SimulationSettingsToJson(const SimulationSettings& settings);

// Checks a lux value: positive and at most 200000 (bright sunlight), naming `where`.
void ValidateLux(double lux, const std::string& where);

}  // namespace photomodel
