// A frame source rendered on demand with the ideal renderer (engine/synthetic_scene.h): the demo
// shirt under every requested cloth id and condition, at a ground-truth pose derived from a seed
// and the frame key. The illumination does not change the ideal images. For tests and for
// end-to-end runs without a dataset: the spec's {"synthetic": {...}} dataset kind.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/frame_source.h"
#include "engine/ideal_renderer.h"

namespace photomodel {

struct SyntheticSourceOptions {
  std::vector<std::string> cloths = {"No.1", "No.2", "No.3"};
  std::vector<std::string> light_sources = {"fluorescent", "led"};
  std::vector<double> lux = {100, 400, 700, 1000, 1300};
  int repeats = 1;
  double image_scale = 1.0;     // scales every camera's image size and intrinsics
  uint64_t seed = 7;            // ground-truth poses
  double max_offset_mm = 30.0;  // |x|, |y| of the true pose; z within +-max_offset_mm / 2 of 685
  double max_yaw_deg = 180.0;   // |in-plane angle| of the true pose
  void Validate(const std::string& where) const;
};
Json SyntheticSourceOptionsToJson(const SyntheticSourceOptions& options);
SyntheticSourceOptions SyntheticSourceOptionsFromJson(const JsonReader& reader);

class SyntheticFrameSource : public FrameSource {
 public:
  explicit SyntheticFrameSource(SyntheticSourceOptions options);
  std::string Describe() const override;
  const StereoRig& Rig() const override { return rig_; }
  const ModelCamera& GetModelCamera() const override { return model_camera_; }
  std::vector<FrameKey> Keys() const override;
  StereoFrame LoadFrame(const FrameKey& key) override;
  ModelImagePair LoadModelImages(const std::string& cloth_id, const Condition& condition) override;
  Pose GroundTruth(const FrameKey& key) const;

 private:
  bool Known(const std::string& cloth_id, const Condition& condition) const;
  SyntheticSourceOptions options_;
  StereoRig rig_;
  ModelCamera model_camera_;
  PlanarCloth cloth_;
};

}  // namespace photomodel
