// The physically based stereo simulator. Per pixel: the ray hits the table plane (the cloth lies
// on the background sheet); the spectral irradiance of the light source scaled to the frame's lux
// (on the table) times the spectral reflectance of the texel (or of the sheet) times the camera's
// spectral sensitivities gives expected electrons; mild wrinkles tilt the normal (Lambert shading
// against a lamp `light_tilt_deg` off the normal) and glossy cloths add a neutral Blinn-Phong
// highlight; then the camera model exposes (auto/fixed), adds shot and read noise, clips, white
// balances, colour-corrects, applies its transfer curve and quantises to 8 bits.
//
// Speed: per cloth and (light, camera) the texel responses (electrons per ms at 1 lx) are computed
// once and cached (the camera response is linear in the light, so lux only scales them); the
// plane maps of the fixed cameras are cached per pose.
//
// The lab (issue 15): the cloth is re-placed between the model photo and each frame (pose jitter
// plus a smooth non-rigid deformation per (cloth, repeat), datasets/lab_deformation.h; the true
// pose is the best rigid alignment); ambient light (daylight through a window) adds to the lamp,
// which is dimmed so that a lux meter at the cloth reads the frame's lux; each camera meters and
// white-balances its own picture.
//
// Determinism: a frame depends only on the settings and its key: the noise seed is
// DeriveSeed(seed, "frame/" + key), the wrinkles, pose jitter and deformation DeriveSeed(seed,
// "scene/<placement>") etc., the placement being "<cloth>/r<repeat>" (the cloth lies still while
// the light changes) or, with "replacement": "per_frame", the frame key; model images
// DeriveSeed(seed, "model/<cloth>/<condition>").
#pragma once

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "datasets/camera_model.h"
#include "datasets/cloth_spec.h"
#include "datasets/lab_deformation.h"
#include "datasets/simulation_settings.h"
#include "datasets/spectrum.h"
#include "engine/frame_source.h"
#include "engine/ideal_renderer.h"
#include "engine/photo_model.h"
#include "engine/stereo_rig.h"

namespace photomodel {

class StereoSimulator {
 public:
  explicit StereoSimulator(SimulationSettings settings);

  const SimulationSettings& settings() const { return settings_; }
  const StereoRig& Rig() const { return rig_; }
  const ModelCamera& GetModelCamera() const { return model_camera_; }
  std::vector<FrameKey> Keys() const { return settings_.Keys(); }

  // The true pose (hand_from_cloth) of a frame: the observation pose plus jitter, then the best
  // rigid alignment of the model onto the deformed cloth (docs/formats.md).
  Pose TruePose(const FrameKey& key);
  // Where the cloth was laid (hand_from_cloth before deformation): the observation pose + jitter.
  Pose PlacementPose(const FrameKey& key) const;
  // The re-placement deformation of a frame (rigid when deformation.rms_mm is 0).
  std::shared_ptr<const ClothDeformation> Deformation(const FrameKey& key);
  // The same for "replacement": "per_repeat" (the default), where they depend on (cloth, repeat)
  // only; with "per_frame" these throw std::logic_error (use the FrameKey overloads).
  Pose TruePose(const std::string& cloth_id, int repeat);
  Pose PlacementPose(const std::string& cloth_id, int repeat) const;
  // What a placement is named in seeds: "<cloth>/r<repeat>" per repeat, the frame key per frame.
  std::string PlacementName(const FrameKey& key) const;
  // The ambient illuminance at one frame (drawn per frame around ambient.lux) and the lamp's
  // share of the nominal lux (the lamp dimmed so that the meter reads the total; >= 0).
  double AmbientLux(const std::string& seed_name) const;
  static double LampLux(double nominal_lux, double ambient_lux) {
    return std::max(0.0, nominal_lux - ambient_lux);
  }
  StereoFrame RenderFrame(const FrameKey& key);
  // The frame of `key` with the cloth at `hand_from_cloth` instead of its true pose: a cloth
  // moving under the hand cameras (tracking). `sequence_index` seeds the noise of each frame.
  StereoFrame RenderFrameAtPose(const FrameKey& key, const Pose& hand_from_cloth, int sequence_index);
  ModelImagePair RenderModelImages(const std::string& cloth_id, const Condition& condition);
  // The cloth's mask (255 where alpha > 0.5) as the model camera sees it, for tests.
  cv::Mat ModelCameraClothMask(const std::string& cloth_id);

  // Expected electrons per ms (CV_32FC3, camera RGB) of one view: camera 0/1 = left/right,
  // 2 = model camera. `cloth_id` empty: the sheet only. Exposed for tests.
  cv::Mat ExpectedElectronsPerMs(int camera_index, const RigidTransform& camera_from_table,
                                 const std::string& cloth_id, const Condition& condition,
                                 uint64_t scene_seed);
  const CameraModel& Camera(int camera_index) const;
  const ClothSpec& Cloth(const std::string& cloth_id);
  // The spectral irradiance on the table (W/m^2/nm) for a condition: the lamp, dimmed, plus the
  // ambient light at its mean level; its illuminance is the condition's lux (unless the ambient
  // alone is brighter).
  Spectrum Irradiance(const Condition& condition);

 private:
  struct ClothAssets {
    ClothSpec spec;
    PlanarCloth texture;
    cv::Point2d origin_texel;
    cv::Mat alpha;  // CV_32F 0-1
  };
  struct Response {     // per (cloth, light, camera)
    cv::Mat electrons;  // CV_32FC3: alpha-premultiplied electrons per ms at 1 lx
    cv::Vec3f white;    // a perfect white at 1 lx (for highlights)
  };
  const ClothAssets& Assets(const std::string& cloth_id);
  const Response& GetResponse(const std::string& cloth_id, const std::string& light_source,
                              int camera_index);
  cv::Vec3f SheetResponse(const std::string& light_source, int camera_index);
  // Expected electrons per ms from the lamp (at lamp_lux) and from the ambient light (at
  // ambient_lux; empty when 0), kept apart because only the lamp flickers.
  struct Light {
    cv::Mat lamp, ambient;
  };
  Light ExpectedLight(int camera_index, const RigidTransform& camera_from_table,
                      const std::string& cloth_id, const std::string& light_source,
                      double lamp_lux, double ambient_lux, uint64_t scene_seed,
                      const ClothDeformation* deformation);
  const Spectrum& RelativeSpd(const std::string& light_source);
  cv::Mat PlaneMap(int camera_index, const RigidTransform& camera_from_table);
  double FlickerFactor(const std::string& light_source, double exposure_ms, Rng& rng) const;
  cv::Mat Shoot(int camera_index, const Light& light, const std::string& light_source, Rng& rng,
                Json* meta);
  StereoFrame RenderAt(const FrameKey& key, const Pose& placement, Rng& rng,
                       const ClothDeformation* deformation, const Pose& truth);

  SimulationSettings settings_;
  std::map<std::string, LightSpec> lights_;
  StereoRig rig_;
  ModelCamera model_camera_;
  std::unique_ptr<CameraModel> stereo_camera_, model_camera_model_;
  Spectrum sheet_reflectance_;

  std::mutex mutex_;  // guards the caches below
  std::map<std::string, std::unique_ptr<ClothAssets>> assets_;
  std::map<std::string, std::unique_ptr<Response>> responses_;
  std::map<std::string, Spectrum> spds_;
  std::map<std::string, cv::Mat> plane_maps_;
  std::map<std::string, std::shared_ptr<const ClothDeformation>> deformations_;
};

}  // namespace photomodel
