// Detect, then track (engine/tracking_detection.h): the first frame's poses, from the feature peer
// on a textured cloth and from the single-shot pipeline on a plain one the peer cannot match.
#include "engine/tracking_detection.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cstdio>

#include "engine/synthetic_scene.h"
#include "engine/truth_frame.h"

namespace photomodel {
namespace {

// The demo shirt's outline in one plain blue: a shape no turn maps onto itself, and no texture for
// ORB to match inside it.
PlanarCloth PlainShirt() {
  PlanarCloth cloth = DemoShirt();
  cv::Mat& t = cloth.texture_rgba;
  for (int y = 0; y < t.rows; ++y)
    for (int x = 0; x < t.cols; ++x) {
      cv::Vec4b& p = t.at<cv::Vec4b>(y, x);
      if (p[3] > 0) p = cv::Vec4b(40, 70, 190, p[3]);
    }
  return cloth;
}

struct Detection {
  bool peer_found = false;
  double te_mm = 1e9, re_deg = 1e9;  // of the first pose
};

Detection Detect(const PlanarCloth& cloth, const Pose& hand_from_cloth) {
  const ModelCamera camera = DefaultModelCamera();
  const ModelImagePair images = RenderIdealModelImages(camera, cloth, DefaultBackgroundRgb());
  const PhotoModel model =
      BuildPhotoModel(images.background_rgb, images.cloth_rgb, camera, ModelOptions{});
  const StereoFrame frame =
      RenderIdealStereoFrame(DefaultRig(), cloth, hand_from_cloth, DefaultBackgroundRgb());
  const TrackingDetector detector(images, camera, model, FitnessOptions{},
                                  TrackingAccurateOptions(), SearchSpace::PaperDefault(), 3);
  const std::vector<Pose> poses = detector.Detect(DefaultRig(), frame.left_rgb, frame.right_rgb);
  Detection d;
  d.peer_found = FeaturePoseEstimator(images, camera, ModelOptions{}, DefaultFeatureSeed())
                     .Estimate(DefaultRig(), frame.left_rgb, frame.right_rgb)
                     .found;
  if (poses.empty()) return d;
  const Pose truth = *GroundTruthInModelFrame(frame.meta, model, camera, "test");
  d.te_mm = TranslationErrorMm(poses.front(), truth);
  d.re_deg = RotationErrorDeg(poses.front(), truth);
  std::printf("peer %s; first pose te %.2f mm, re %.2f deg\n",
              d.peer_found ? "found it" : "found nothing", d.te_mm, d.re_deg);
  return d;
}

TEST(TrackingDetectorTest, TheTexturedShirtIsFoundByThePeer) {
  const Detection d = Detect(DemoShirt(), PoseFromEulerDeg(15, -10, kObservationDistanceMm, 25));
  EXPECT_TRUE(d.peer_found);
  EXPECT_LT(d.te_mm, 10.0);
  EXPECT_LT(d.re_deg, 5.0);
}

// Where the peer finds nothing, the single-shot pipeline still puts the first frame on the cloth.
TEST(TrackingDetectorTest, APlainClothIsFoundByTheSingleShotPipeline) {
  const Detection d = Detect(PlainShirt(), PoseFromEulerDeg(-20, 15, kObservationDistanceMm, 120));
  EXPECT_FALSE(d.peer_found);
  EXPECT_LT(d.te_mm, 3.0);  // 0.46 mm, 0.26 deg measured
  EXPECT_LT(d.re_deg, 2.0);
}

}  // namespace
}  // namespace photomodel
