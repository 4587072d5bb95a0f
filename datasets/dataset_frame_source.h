// A FrameSource over a dataset directory (datasets/dataset_manifest.h). The constructor validates
// the whole dataset (manifest, calibrations, every image's header and size) and throws one
// InputError listing every problem with its file.
#pragma once

#include <string>

#include "datasets/dataset_manifest.h"
#include "engine/frame_source.h"

namespace photomodel {

class DatasetFrameSource : public FrameSource {
 public:
  explicit DatasetFrameSource(const std::string& dir);

  std::string Describe() const override { return "dataset " + dir_; }
  const StereoRig& Rig() const override { return rig_; }
  const ModelCamera& GetModelCamera() const override { return model_camera_; }
  std::vector<FrameKey> Keys() const override;
  StereoFrame LoadFrame(const FrameKey& key) override;
  // Exact condition match; throws InputError listing the conditions the dataset has for the cloth.
  ModelImagePair LoadModelImages(const std::string& cloth_id, const Condition& condition) override;

  const DatasetManifest& manifest() const { return manifest_; }

 private:
  std::string dir_;
  DatasetManifest manifest_;
  StereoRig rig_;
  ModelCamera model_camera_;
};

}  // namespace photomodel
