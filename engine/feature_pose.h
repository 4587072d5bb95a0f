// An optimizer-free peer of the photo-model GA: OpenCV features (ORB or AKAZE) matched between
// the model camera's cloth image and each hand camera, a RANSAC homography per view from the
// cloth plane (in mm, the photo-model's frame) to the image, decomposed with the camera's
// intrinsics into a pose, and the two views' poses fused in the hand frame. It uses grey-level
// texture where the photo-model uses hue, so it shows where each wins under illumination change.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string>

#include "engine/frame_source.h"
#include "engine/photo_model.h"

namespace photomodel {

enum class FeatureKind { kOrb, kAkaze };
std::string ToString(FeatureKind kind);

struct FeaturePoseOptions {
  FeatureKind features = FeatureKind::kOrb;
  int max_features = 2000;          // ORB keypoints per image
  double ratio = 0.8;               // Lowe's ratio test
  double ransac_threshold_px = 3.0;
  int min_inliers = 12;             // per view, to trust its homography
  void Validate(const std::string& where) const;
};

// The peer's own settings as JSON (docs: experiments/README.md), without a "kind": the trial
// method's and kind "accurate"'s readers reject unknown keys, each with its own extra ones.
Json FeaturePoseSettingsToJson(const FeaturePoseOptions& o);
FeaturePoseOptions FeaturePoseSettingsFromJson(const JsonReader& r);

struct FeaturePoseResult {
  bool found = false;                 // at least one view had enough inliers
  Pose pose;                          // hand_from_model
  int inliers_left = 0, inliers_right = 0;
  std::string failure;                // why not found
};

class FeaturePoseEstimator {
 public:
  // The model view: the model camera's cloth image and the same model options the photo-model was
  // made with (its S_in mask restricts the features to the cloth and gives the frame origin).
  FeaturePoseEstimator(const ModelImagePair& model_images, const ModelCamera& model_camera,
                       const ModelOptions& model_options, FeaturePoseOptions options = {});
  FeaturePoseResult Estimate(const StereoRig& rig, const cv::Mat& left_rgb, const cv::Mat& right_rgb) const;
  int model_keypoints() const { return static_cast<int>(model_points_mm_.size()); }

 private:
  FeaturePoseOptions options_;
  std::vector<cv::Point2f> model_points_mm_;  // keypoints on the cloth plane, model frame
  cv::Mat model_descriptors_;
};

}  // namespace photomodel
