#include "datasets/stereo_simulator.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "datasets/cloth_texture.h"
#include "datasets/colorimetry.h"
#include "datasets/illuminant.h"
#include "datasets/reflectance_basis.h"
#include "engine/error.h"
#include "engine/pose_json.h"
#include "engine/rng.h"
#include "engine/synthetic_scene.h"

namespace photomodel {
namespace {

constexpr int kWrinkleWaves = 5;
constexpr const char* kAmbient = "#ambient";  // the ambient light's name in the caches
constexpr int kDeformationPointStep = 4;      // texels between the cloth points of the fit

struct Wave {
  double kx, ky, amplitude, phase;
};

std::vector<Wave> WrinkleWaves(uint64_t seed, double amplitude_mm, double wavelength_mm) {
  Rng rng(seed);
  std::vector<Wave> waves;
  for (int k = 0; k < kWrinkleWaves; ++k) {
    const double angle = rng.Uniform(0, M_PI);
    const double wavelength = wavelength_mm * rng.Uniform(0.6, 1.6);
    const double f = 2 * M_PI / wavelength;
    waves.push_back(Wave{f * std::cos(angle), f * std::sin(angle),
                         amplitude_mm * rng.Uniform(0.5, 1.0) / std::sqrt(kWrinkleWaves / 2.0),
                         rng.Uniform(0, 2 * M_PI)});
  }
  return waves;
}

std::string LuxText(double lux) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6g", lux);
  return buffer;
}

}  // namespace

StereoSimulator::StereoSimulator(SimulationSettings settings) : settings_(std::move(settings)) {
  lights_ = settings_.ResolvedLights();
  rig_ = settings_.rig_path.empty() ? DefaultRig() : LoadRig(settings_.rig_path);
  model_camera_ = settings_.model_camera_path.empty()
                      ? DefaultModelCamera()
                      : LoadModelCamera(settings_.model_camera_path);
  stereo_camera_ = std::make_unique<CameraModel>(settings_.camera, settings_.base_dir);
  model_camera_model_ =
      std::make_unique<CameraModel>(settings_.model_camera_settings, settings_.base_dir);
  const cv::Vec3b& bg = settings_.background_rgb;
  sheet_reflectance_ = ReflectanceBasis::Default().FromSrgb8(bg[0], bg[1], bg[2]);
  // Fail early on unknown SPDs and cloths.
  for (const auto& l : settings_.light_sources) RelativeSpd(l);
  for (const auto& c : settings_.ResolvedModelConditions()) RelativeSpd(c.light_source);
  for (const auto& key : settings_.Keys()) Assets(key.cloth_id);
  if (settings_.ambient.lux > 0) RelativeSpd(kAmbient);
  // One-push white balance: a white card under the lab light (lamp dimmed + mean ambient), or
  // under each lamp in turn.
  CheckOnePushLights(settings_, JsonReader(Json::object(), "simulation"));
  for (auto* camera : {stereo_camera_.get(), model_camera_model_.get()}) {
    const SimCameraSettings& c = camera->settings();
    if (c.white_balance != WhiteBalanceMode::kOnePush) continue;
    if (camera->OnePushEachLamp()) {
      for (const auto& [name, spec] : lights_)
        camera->SetOnePushWhite(name, Irradiance(Condition{name, c.one_push_lux}));
      continue;
    }
    camera->SetOnePushWhite(Irradiance(Condition{c.one_push_light, c.one_push_lux}));
  }
}

const CameraModel& StereoSimulator::Camera(int camera_index) const {
  return camera_index == 2 ? *model_camera_model_ : *stereo_camera_;
}

const Spectrum& StereoSimulator::RelativeSpd(const std::string& light_source) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = spds_.find(light_source);
  if (it != spds_.end()) return it->second;
  if (light_source == kAmbient)
    return spds_
        .emplace(light_source,
                 LoadIlluminant(settings_.ambient.SpdName(), "ambient.spd", settings_.base_dir))
        .first->second;
  auto light = lights_.find(light_source);
  if (light == lights_.end()) {
    std::vector<std::string> names;
    for (const auto& [n, spec] : lights_) names.push_back(n);
    std::string message = "unknown light source \"" + light_source + "\"";
    if (auto near = NearestName(light_source, names))
      message += " (did you mean \"" + *near + "\"?)";
    throw InputError("simulation", message);
  }
  const Spectrum spd =
      LoadIlluminant(light->second.spd, "lights." + light_source + ".spd", settings_.base_dir);
  return spds_.emplace(light_source, spd).first->second;
}

Spectrum StereoSimulator::Irradiance(const Condition& condition) {
  const double ambient = settings_.ambient.lux;
  Spectrum e = ScaleToLux(RelativeSpd(condition.light_source), LampLux(condition.lux, ambient));
  if (ambient > 0) e = e + ScaleToLux(RelativeSpd(kAmbient), ambient);
  return e;
}

double StereoSimulator::AmbientLux(const std::string& seed_name) const {
  const AmbientSpec& a = settings_.ambient;
  if (!(a.lux > 0)) return 0.0;
  if (!(a.spread > 0)) return a.lux;
  // Log-normal around the mean level (its mean is a.lux).
  Rng rng(DeriveSeed(settings_.seed, "ambient/" + seed_name));
  const double sigma = std::sqrt(std::log(1.0 + a.spread * a.spread));
  return a.lux * std::exp(sigma * rng.Normal() - 0.5 * sigma * sigma);
}

std::string StereoSimulator::PlacementName(const FrameKey& key) const {
  if (settings_.replace_per_frame) return key.ToString();
  return key.cloth_id + "/r" + std::to_string(key.repeat);
}

std::shared_ptr<const ClothDeformation> StereoSimulator::Deformation(const FrameKey& frame) {
  const std::string key = PlacementName(frame);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = deformations_.find(key);
    if (it != deformations_.end()) return it->second;
  }
  const ClothAssets& a = Assets(frame.cloth_id);
  std::vector<Eigen::Vector2d> points;
  if (settings_.deformation.rms_mm > 0) {
    // The cloth's points: texel centres inside it (alpha > 0.5), on a grid, in the cloth frame.
    for (int y = 0; y < a.alpha.rows; y += kDeformationPointStep)
      for (int x = 0; x < a.alpha.cols; x += kDeformationPointStep)
        if (a.alpha.at<float>(y, x) > 0.5f)
          points.emplace_back((x + 0.5 - a.origin_texel.x) * a.texture.mm_per_texel,
                              (y + 0.5 - a.origin_texel.y) * a.texture.mm_per_texel);
  }
  auto deformation = std::make_shared<const ClothDeformation>(
      points, settings_.deformation, DeriveSeed(settings_.seed, "deformation/" + key));
  std::lock_guard<std::mutex> lock(mutex_);
  if (deformations_.size() > 64) deformations_.clear();  // frames hold their own reference
  return deformations_.emplace(key, deformation).first->second;
}

const ClothSpec& StereoSimulator::Cloth(const std::string& cloth_id) {
  return Assets(cloth_id).spec;
}

const StereoSimulator::ClothAssets& StereoSimulator::Assets(const std::string& cloth_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = assets_.find(cloth_id);
  if (it != assets_.end()) return *it->second;
  auto a = std::make_unique<ClothAssets>();
  a->spec = LoadClothSpec(cloth_id, settings_.base_dir);
  a->texture = GenerateClothTexture(a->spec);
  a->origin_texel = a->texture.OriginTexel();
  std::vector<cv::Mat> planes;
  cv::split(a->texture.texture_rgba, planes);
  planes[3].convertTo(a->alpha, CV_32F, 1.0 / 255.0);
  return *assets_.emplace(cloth_id, std::move(a)).first->second;
}

const StereoSimulator::Response& StereoSimulator::GetResponse(const std::string& cloth_id,
                                                              const std::string& light_source,
                                                              int camera_index) {
  const std::string key =
      cloth_id + "|" + light_source + "|" + std::to_string(camera_index == 2 ? 2 : 0);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = responses_.find(key);
    if (it != responses_.end()) return *it->second;
  }
  const ClothAssets& assets = Assets(cloth_id);
  const Spectrum e1 = ScaleToLux(RelativeSpd(light_source), 1.0);
  const CameraModel& camera = Camera(camera_index);
  std::array<Spectrum, 3> weighted;
  for (int c = 0; c < 3; ++c) weighted[c] = e1 * camera.ElectronWeights()[c];
  const ReflectanceBasis& basis = ReflectanceBasis::Default();
  auto response = std::make_unique<Response>();
  const cv::Mat& t = assets.texture.texture_rgba;
  response->electrons = cv::Mat(t.size(), CV_32FC4, cv::Scalar(0, 0, 0, 0));
  std::unordered_map<uint32_t, cv::Vec3f> by_colour;
  for (int y = 0; y < t.rows; ++y) {
    for (int x = 0; x < t.cols; ++x) {
      const cv::Vec4b p = t.at<cv::Vec4b>(y, x);
      if (p[3] == 0) continue;
      const uint32_t code = (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
      auto found = by_colour.find(code);
      if (found == by_colour.end()) {
        const Spectrum r = basis.FromSrgb8(p[0], p[1], p[2]);
        cv::Vec3f e;
        for (int c = 0; c < 3; ++c) e[c] = static_cast<float>(Integrate(weighted[c], r));
        found = by_colour.emplace(code, e).first;
      }
      const float a = p[3] / 255.0f;
      response->electrons.at<cv::Vec4f>(y, x) =
          cv::Vec4f(found->second[0] * a, found->second[1] * a, found->second[2] * a, a);
    }
  }
  for (int c = 0; c < 3; ++c)
    response->white[c] = static_cast<float>(Integrate(weighted[c], Spectrum::Constant(1.0)));
  std::lock_guard<std::mutex> lock(mutex_);
  return *responses_.emplace(key, std::move(response)).first->second;
}

cv::Vec3f StereoSimulator::SheetResponse(const std::string& light_source, int camera_index) {
  const Eigen::Vector3d e =
      Camera(camera_index)
          .ElectronsPerMs(ScaleToLux(RelativeSpd(light_source), 1.0), sheet_reflectance_);
  return cv::Vec3f(static_cast<float>(e[0]), static_cast<float>(e[1]), static_cast<float>(e[2]));
}

cv::Mat StereoSimulator::PlaneMap(int camera_index, const RigidTransform& camera_from_table) {
  std::string key = std::to_string(camera_index) + ":";
  const Eigen::Matrix4d m = camera_from_table.matrix();
  for (int i = 0; i < 16; ++i) key += LuxText(m(i / 4, i % 4)) + ",";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = plane_maps_.find(key);
    if (it != plane_maps_.end()) return it->second;
  }
  const PinholeCamera& camera =
      camera_index == 2 ? model_camera_.camera : rig_[camera_index].camera;
  cv::Mat map = ComputePlaneMap(camera, camera_from_table);
  std::lock_guard<std::mutex> lock(mutex_);
  if (plane_maps_.size() > 64) plane_maps_.clear();
  plane_maps_[key] = map;
  return map;
}

cv::Mat StereoSimulator::ExpectedElectronsPerMs(int camera_index,
                                                const RigidTransform& camera_from_table,
                                                const std::string& cloth_id,
                                                const Condition& condition, uint64_t scene_seed) {
  ValidateLux(condition.lux, "condition " + condition.light_source);
  const double ambient = settings_.ambient.lux;
  Light light = ExpectedLight(camera_index, camera_from_table, cloth_id, condition.light_source,
                              LampLux(condition.lux, ambient), ambient, scene_seed, nullptr);
  if (!light.ambient.empty()) light.lamp += light.ambient;
  return light.lamp;
}

StereoSimulator::Light StereoSimulator::ExpectedLight(
    int camera_index, const RigidTransform& camera_from_table, const std::string& cloth_id,
    const std::string& light_source, double lamp_lux, double ambient_lux, uint64_t scene_seed,
    const ClothDeformation* deformation) {
  const cv::Mat map = PlaneMap(camera_index, camera_from_table);
  const bool has_ambient = ambient_lux > 0;
  const cv::Vec3f sheet =
      SheetResponse(light_source, camera_index) * static_cast<float>(lamp_lux);
  const cv::Vec3f sheet_ambient =
      has_ambient ? SheetResponse(kAmbient, camera_index) * static_cast<float>(ambient_lux)
                  : cv::Vec3f(0, 0, 0);
  Light light;
  light.lamp = cv::Mat(map.size(), CV_32FC3, cv::Scalar::all(0));
  if (has_ambient) light.ambient = cv::Mat(map.size(), CV_32FC3, cv::Scalar::all(0));
  const Response* response = nullptr;
  const Response* ambient_response = nullptr;
  const ClothAssets* assets = nullptr;
  if (!cloth_id.empty()) {
    assets = &Assets(cloth_id);
    response = &GetResponse(cloth_id, light_source, camera_index);
    if (has_ambient) ambient_response = &GetResponse(cloth_id, kAmbient, camera_index);
  }
  if (deformation != nullptr && deformation->IsRigid()) deformation = nullptr;
  const double tilt = settings_.light_tilt_deg * M_PI / 180.0;
  const Eigen::Vector3d to_light(std::sin(tilt), 0.0, -std::cos(tilt));
  const double flat_shade = std::cos(tilt);
  const Eigen::Vector3d camera_in_table = camera_from_table.inverse().translation();
  std::vector<Wave> waves;
  if (assets != nullptr)
    waves = WrinkleWaves(scene_seed, settings_.wrinkle_amplitude_mm * assets->spec.wrinkle_scale,
                         settings_.wrinkle_wavelength_mm);
  const float lux = static_cast<float>(lamp_lux), ambient = static_cast<float>(ambient_lux);
  for (int v = 0; v < map.rows; ++v) {
    const cv::Vec2f* m = map.ptr<cv::Vec2f>(v);
    cv::Vec3f* o = light.lamp.ptr<cv::Vec3f>(v);
    cv::Vec3f* oa = has_ambient ? light.ambient.ptr<cv::Vec3f>(v) : nullptr;
    for (int u = 0; u < map.cols; ++u) {
      if (std::isnan(m[u][0])) continue;  // the ray misses the table: black
      o[u] = sheet;
      if (oa != nullptr) oa[u] = sheet_ambient;
      if (assets == nullptr) continue;
      // The material point of the cloth that lies here (the inverse of the re-placement).
      double x_mm = m[u][0], y_mm = m[u][1];
      if (deformation != nullptr) {
        const Eigen::Vector2d p = deformation->Undeform(Eigen::Vector2d(x_mm, y_mm));
        x_mm = p.x();
        y_mm = p.y();
      }
      // Bilinear, alpha-premultiplied lookup of the texel responses.
      const cv::Mat& t = response->electrons;
      const double tx = x_mm / assets->texture.mm_per_texel + assets->origin_texel.x - 0.5;
      const double ty = y_mm / assets->texture.mm_per_texel + assets->origin_texel.y - 0.5;
      const int x0 = static_cast<int>(std::floor(tx)), y0 = static_cast<int>(std::floor(ty));
      if (x0 < -1 || y0 < -1 || x0 >= t.cols || y0 >= t.rows) continue;
      const float fx = static_cast<float>(tx - x0), fy = static_cast<float>(ty - y0);
      auto sample = [&](const cv::Mat& texels) {
        cv::Vec4f s(0, 0, 0, 0);
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int x = x0 + dx, y = y0 + dy;
            if (x < 0 || y < 0 || x >= texels.cols || y >= texels.rows) continue;
            s += texels.at<cv::Vec4f>(y, x) * ((dx ? fx : 1 - fx) * (dy ? fy : 1 - fy));
          }
        return s;
      };
      const cv::Vec4f s = sample(t);
      const float alpha = s[3];
      if (alpha <= 0) continue;
      // Wrinkles: the height field's gradient tilts the normal (towards the viewer: -z).
      double gx = 0, gy = 0;
      for (const Wave& w : waves) {
        const double c = w.amplitude * std::cos(w.kx * x_mm + w.ky * y_mm + w.phase);
        gx += c * w.kx;
        gy += c * w.ky;
      }
      const Eigen::Vector3d normal = Eigen::Vector3d(-gx, -gy, -1.0).normalized();
      const double n_dot_l = std::max(0.0, normal.dot(to_light));
      const float shade = static_cast<float>(n_dot_l / flat_shade);
      cv::Vec3f cloth(s[0], s[1], s[2]);
      cloth *= shade;
      if (assets->spec.specular > 0 && n_dot_l > 0) {
        const Eigen::Vector3d to_camera =
            (camera_in_table - Eigen::Vector3d(m[u][0], m[u][1], 0)).normalized();
        const Eigen::Vector3d half = (to_light + to_camera).normalized();
        const double n_dot_h = std::max(0.0, normal.dot(half));
        const double spec = assets->spec.specular * (assets->spec.shininess + 8) / 8 *
                            std::pow(n_dot_h, assets->spec.shininess);
        cloth += response->white * static_cast<float>(alpha * spec * shade);
      }
      o[u] = cloth * lux + sheet * (1.0f - alpha);
      if (oa != nullptr) {
        // Diffuse light from a wide window: no shading by the wrinkles, no highlight.
        const cv::Vec4f a = sample(ambient_response->electrons);
        oa[u] = cv::Vec3f(a[0], a[1], a[2]) * ambient + sheet_ambient * (1.0f - alpha);
      }
    }
  }
  return light;
}

double StereoSimulator::FlickerFactor(const std::string& light_source, double exposure_ms,
                                      Rng& rng) const {
  const FlickerSpec& f = lights_.at(light_source).flicker;
  const double phase = rng.Uniform();  // where in the flicker cycle the exposure starts
  if (!f.enabled || f.depth <= 0) return 1.0;
  // Mean of 1 + depth * sin(2 pi f t) over [t0, t0 + T].
  const double w = 2 * M_PI * f.frequency_hz, t0 = phase / f.frequency_hz, t = exposure_ms * 1e-3;
  return 1.0 + f.depth * (std::cos(w * t0) - std::cos(w * (t0 + t))) / (w * t);
}

cv::Mat StereoSimulator::Shoot(int camera_index, const Light& light,
                               const std::string& light_source, Rng& rng, Json* meta) {
  const CameraModel& camera = Camera(camera_index);
  cv::Mat rgb;
  double flicker = 1.0;
  if (light.ambient.empty()) {
    const ExposureInfo info = camera.Meter(light.lamp, light_source);
    flicker = FlickerFactor(light_source, info.exposure_ms, rng);
    rgb = camera.Develop(camera.Expose(light.lamp, info, flicker, rng), info);
    if (meta != nullptr) *meta = ExposureInfoToJson(info);
  } else {
    // The camera meters the total; only the lamp flickers.
    const cv::Mat total = light.lamp + light.ambient;
    const ExposureInfo info = camera.Meter(total, light_source);
    flicker = FlickerFactor(light_source, info.exposure_ms, rng);
    const cv::Mat flickered = light.lamp * flicker + light.ambient;
    rgb = camera.Develop(camera.Expose(flickered, info, 1.0, rng), info);
    if (meta != nullptr) *meta = ExposureInfoToJson(info);
  }
  if (meta != nullptr) (*meta)["flicker_factor"] = flicker;
  return rgb;
}

Pose StereoSimulator::TruePose(const std::string& cloth_id, int repeat) {
  if (settings_.replace_per_frame)
    throw std::logic_error("TruePose(cloth, repeat) with per-frame replacement: pass the frame key");
  return TruePose(FrameKey{cloth_id, Condition{}, repeat});
}

Pose StereoSimulator::PlacementPose(const std::string& cloth_id, int repeat) const {
  if (settings_.replace_per_frame)
    throw std::logic_error("PlacementPose(cloth, repeat) with per-frame replacement: pass the key");
  return PlacementPose(FrameKey{cloth_id, Condition{}, repeat});
}

Pose StereoSimulator::TruePose(const FrameKey& key) {
  const Pose placement = PlacementPose(key);
  if (!(settings_.deformation.rms_mm > 0)) return placement;
  // Model point p lies at Deform(p) in the placement's cloth frame, best matched by BestRigid(p).
  const PlanarRigid fit = Deformation(key)->BestRigid();
  RigidTransform correction = RigidTransform::Identity();
  correction.linear() =
      Eigen::AngleAxisd(fit.angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  correction.translation() = Eigen::Vector3d(fit.t.x(), fit.t.y(), 0.0);
  return TransformToPose(PoseToTransform(placement) * correction);
}

Pose StereoSimulator::PlacementPose(const FrameKey& key) const {
  if (settings_.jitter_translation_mm <= 0 && settings_.jitter_rotation_deg <= 0)
    return settings_.observation_pose;
  Rng rng(DeriveSeed(settings_.seed, "pose/" + PlacementName(key)));
  const double t = settings_.jitter_translation_mm,
               r = settings_.jitter_rotation_deg * M_PI / 180.0;
  RigidTransform hand_from_cloth = PoseToTransform(settings_.observation_pose);
  const Eigen::Vector3d d(rng.Uniform(-t, t), rng.Uniform(-t, t), rng.Uniform(-t, t));
  const double angle = rng.Uniform(-r, r);
  hand_from_cloth.translation() += d;
  hand_from_cloth.linear() = hand_from_cloth.linear() *
                             Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return TransformToPose(hand_from_cloth);
}

StereoFrame StereoSimulator::RenderFrame(const FrameKey& key) {
  if (key.repeat < 0)
    throw InputError("simulation", "frame " + key.ToString() + ": repeat must be >= 0");
  Rng rng(DeriveSeed(settings_.seed, "frame/" + key.cloth_id + "/" + key.condition.light_source +
                                         "/" + LuxText(key.condition.lux) + "/r" +
                                         std::to_string(key.repeat)));
  const std::shared_ptr<const ClothDeformation> deformation = Deformation(key);
  return RenderAt(key, PlacementPose(key), rng, deformation.get(), TruePose(key));
}

StereoFrame StereoSimulator::RenderFrameAtPose(const FrameKey& key, const Pose& hand_from_cloth,
                                               int sequence_index) {
  Rng rng(DeriveSeed(settings_.seed, "moving/" + key.ToString() + "/" + std::to_string(sequence_index)));
  return RenderAt(key, hand_from_cloth, rng, nullptr, hand_from_cloth);
}

StereoFrame StereoSimulator::RenderAt(const FrameKey& key, const Pose& placement, Rng& rng,
                                      const ClothDeformation* deformation, const Pose& truth) {
  ValidateLux(key.condition.lux, "condition " + key.condition.light_source);
  const uint64_t scene_seed =
      DeriveSeed(settings_.seed, "scene/" + PlacementName(key));
  const double ambient = AmbientLux("frame/" + key.ToString());
  const double lamp = LampLux(key.condition.lux, ambient);
  StereoFrame frame;
  frame.meta.key = key;
  Json sides[2];
  for (int side = 0; side < 2; ++side) {
    const RigidTransform camera_from_table =
        rig_[side].camera_from_hand * PoseToTransform(placement);
    const Light light = ExpectedLight(side, camera_from_table, key.cloth_id,
                                      key.condition.light_source, lamp, ambient, scene_seed,
                                      deformation);
    (side == 0 ? frame.left_rgb : frame.right_rgb) =
        Shoot(side, light, key.condition.light_source, rng, &sides[side]);
  }
  if (settings_.ground_truth) {
    frame.meta.ground_truth = truth;
    frame.meta.truth_frame = TruthFrame::kModelCameraAxis;
  }
  if (Cloth(key.cloth_id).symmetric) frame.meta.symmetries_deg = {180.0};
  // A lux meter (the paper's MW700: +-5 % class) at the cloth, reading the total light.
  frame.meta.measured_lux = (lamp + ambient) * (1.0 + 0.02 * rng.Normal());
  frame.meta.extra = Json{{"simulated", true},
                          {"spd", lights_.at(key.condition.light_source).spd},
                          {"left", sides[0]},
                          {"right", sides[1]}};
  if (settings_.ambient.lux > 0) {
    frame.meta.extra["lamp_lux"] = lamp;
    frame.meta.extra["ambient_lux"] = ambient;
  }
  if (deformation != nullptr && !deformation->IsRigid())
    frame.meta.extra["deformation_rms_mm"] = deformation->ResidualRms();
  return frame;
}

ModelImagePair StereoSimulator::RenderModelImages(const std::string& cloth_id,
                                                  const Condition& condition) {
  RigidTransform camera_from_table = RigidTransform::Identity();
  camera_from_table.translation() = Eigen::Vector3d(0, 0, model_camera_.distance_to_table_mm);
  const std::string base =
      "model/" + cloth_id + "/" + condition.light_source + "/" + LuxText(condition.lux);
  const uint64_t scene_seed = DeriveSeed(settings_.seed, "model-scene/" + cloth_id);
  ValidateLux(condition.lux, "condition " + condition.light_source);
  const double ambient = AmbientLux(base);
  const double lamp = LampLux(condition.lux, ambient);
  ModelImagePair images;
  Rng background_rng(DeriveSeed(settings_.seed, base + "/background"));
  images.background_rgb = Shoot(2,
                                ExpectedLight(2, camera_from_table, "", condition.light_source,
                                              lamp, ambient, scene_seed, nullptr),
                                condition.light_source, background_rng, nullptr);
  Rng cloth_rng(DeriveSeed(settings_.seed, base + "/cloth"));
  images.cloth_rgb = Shoot(2,
                           ExpectedLight(2, camera_from_table, cloth_id, condition.light_source,
                                         lamp, ambient, scene_seed, nullptr),
                           condition.light_source, cloth_rng, nullptr);
  return images;
}

cv::Mat StereoSimulator::ModelCameraClothMask(const std::string& cloth_id) {
  RigidTransform camera_from_table = RigidTransform::Identity();
  camera_from_table.translation() = Eigen::Vector3d(0, 0, model_camera_.distance_to_table_mm);
  const cv::Mat map = PlaneMap(2, camera_from_table);
  const ClothAssets& a = Assets(cloth_id);
  cv::Mat mask(map.size(), CV_8U, cv::Scalar(0));
  for (int v = 0; v < map.rows; ++v)
    for (int u = 0; u < map.cols; ++u) {
      const cv::Vec2f p = map.at<cv::Vec2f>(v, u);
      if (std::isnan(p[0])) continue;
      const int x = static_cast<int>(std::floor(p[0] / a.texture.mm_per_texel + a.origin_texel.x));
      const int y = static_cast<int>(std::floor(p[1] / a.texture.mm_per_texel + a.origin_texel.y));
      if (x >= 0 && y >= 0 && x < a.alpha.cols && y < a.alpha.rows &&
          a.alpha.at<float>(y, x) > 0.5f)
        mask.at<uint8_t>(v, u) = 255;
    }
  return mask;
}

}  // namespace photomodel
