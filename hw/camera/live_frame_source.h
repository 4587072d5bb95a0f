// The engine's FrameSource over live cameras: every LoadFrame grabs a fresh stereo pair, whatever
// the key (the scene in front of the cameras is what the operator set up for that key). The
// pair's timestamps, skew and the camera settings as read back go into FrameMeta::extra.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/frame_source.h"
#include "hw/camera/stereo_capture.h"

namespace photomodel {

class LiveFrameSource : public FrameSource {
 public:
  // `keys`: what this source is configured to capture (Keys() returns them); empty means one key
  // {"live", {"live", 0}, 0}.
  LiveFrameSource(std::unique_ptr<StereoCapture> capture, StereoRig rig, ModelCamera model_camera,
                  std::vector<FrameKey> keys = {});

  // Model images come from files or a previous capture, not from the stereo pair.
  void SetModelImages(const std::string& cloth_id, const Condition& condition,
                      ModelImagePair images);

  std::string Describe() const override;
  const StereoRig& Rig() const override { return rig_; }
  const ModelCamera& GetModelCamera() const override { return model_camera_; }
  std::vector<FrameKey> Keys() const override { return keys_; }
  // Grabs a pair now; throws InputError if the key is not configured or the grab fails, or if the
  // frames' size differs from the rig's cameras.
  StereoFrame LoadFrame(const FrameKey& key) override;
  ModelImagePair LoadModelImages(const std::string& cloth_id, const Condition& condition) override;

  StereoCapture& Capture() { return *capture_; }

 private:
  std::unique_ptr<StereoCapture> capture_;
  StereoRig rig_;
  ModelCamera model_camera_;
  std::vector<FrameKey> keys_;
  InMemoryFrameSource model_images_;
};

}  // namespace photomodel
