#include "hw/camera/live_frame_source.h"

#include <algorithm>

#include "engine/error.h"

namespace photomodel {

LiveFrameSource::LiveFrameSource(std::unique_ptr<StereoCapture> capture, StereoRig rig,
                                 ModelCamera model_camera, std::vector<FrameKey> keys)
    : capture_(std::move(capture)),
      rig_(std::move(rig)),
      model_camera_(std::move(model_camera)),
      keys_(std::move(keys)),
      model_images_(rig_, model_camera_) {
  if (keys_.empty()) keys_.push_back(FrameKey{"live", Condition{"live", 0}, 0});
}

void LiveFrameSource::SetModelImages(const std::string& cloth_id, const Condition& condition,
                                     ModelImagePair images) {
  model_images_.AddModelImages(cloth_id, condition, std::move(images));
}

std::string LiveFrameSource::Describe() const { return capture_->Describe(); }

StereoFrame LiveFrameSource::LoadFrame(const FrameKey& key) {
  if (std::find(keys_.begin(), keys_.end(), key) == keys_.end()) {
    throw InputError(Describe(),
                     "frame " + key.ToString() + " is not one this live source captures");
  }
  StereoGrab grab = capture_->Grab();
  for (int side = 0; side < 2; ++side) {
    const cv::Mat& image = side == 0 ? grab.left_rgb : grab.right_rgb;
    const PinholeCamera& camera = rig_[side].camera;
    if (image.cols != camera.width || image.rows != camera.height) {
      throw InputError(std::string(side == 0 ? "left" : "right") + " camera",
                       "frame is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                           ", the rig's camera expects " + std::to_string(camera.width) + "x" +
                           std::to_string(camera.height));
    }
  }
  StereoFrame frame;
  frame.left_rgb = std::move(grab.left_rgb);
  frame.right_rgb = std::move(grab.right_rgb);
  frame.meta.key = key;
  frame.meta.extra = {{"capture", StereoGrabMetaToJson(grab)},
                      {"cameras", capture_->SettingsJson()}};
  return frame;
}

ModelImagePair LiveFrameSource::LoadModelImages(const std::string& cloth_id,
                                                const Condition& condition) {
  return model_images_.LoadModelImages(cloth_id, condition);
}

}  // namespace photomodel
