#include "engine/truth_frame.h"

#include <gtest/gtest.h>

#include "engine/accurate_estimator.h"
#include "engine/error.h"
#include "engine/fitness.h"
#include "engine/synthetic_scene.h"

namespace photomodel {
namespace {

// The demo shirt with its left third in the sheet's colour: that part never joins S_in, so the
// photo-model's origin lies right of the cloth's centre, where the renderer's truth puts its frame.
struct OffCentreScene {
  PlanarCloth cloth = DemoShirt();
  ModelCamera camera = DefaultModelCamera();
  PhotoModel model;
  Eigen::Vector2d coloured_centroid_mm;  // the centroid of the part that is not the sheet's colour
};

OffCentreScene MakeOffCentreScene() {
  OffCentreScene s;
  const cv::Vec3b sheet = DefaultBackgroundRgb();
  const cv::Point2d origin = s.cloth.OriginTexel();
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < s.cloth.texture_rgba.rows; ++y)
    for (int x = 0; x < s.cloth.texture_rgba.cols; ++x) {
      cv::Vec4b& t = s.cloth.texture_rgba.at<cv::Vec4b>(y, x);
      if (t[3] == 0) continue;
      if (x < s.cloth.texture_rgba.cols / 3) {
        t = cv::Vec4b(sheet[0], sheet[1], sheet[2], 255);
        continue;
      }
      sx += x + 0.5 - origin.x;
      sy += y + 0.5 - origin.y;
      ++n;
    }
  s.coloured_centroid_mm = Eigen::Vector2d(sx / n, sy / n) * s.cloth.mm_per_texel;
  const ModelImagePair images = RenderIdealModelImages(s.camera, s.cloth, sheet);
  s.model = BuildPhotoModel(images.background_rgb, images.cloth_rgb, s.camera, ModelOptions{});
  return s;
}

TEST(TruthFrameTest, AModelFrameTruthIsUsedAsItIs) {
  const OffCentreScene s = MakeOffCentreScene();
  FrameMeta meta;
  EXPECT_FALSE(GroundTruthInModelFrame(meta, s.model, s.camera, "test"));
  meta.ground_truth = PoseFromEulerDeg(10, -5, 690, 30, 5);
  const Pose truth = *GroundTruthInModelFrame(meta, s.model, s.camera, "test");
  EXPECT_EQ(ToString(truth), ToString(*meta.ground_truth));
}

TEST(TruthFrameTest, TheClothsFrameMovesToTheModelsOrigin) {
  const OffCentreScene s = MakeOffCentreScene();
  ASSERT_GT(s.coloured_centroid_mm.x(), 20.0);  // the scene is what it is meant to be
  const Pose cloth_pose = PoseFromEulerDeg(12, -8, 700, 35, 6, -4);
  const StereoFrame frame =
      RenderIdealStereoFrame(DefaultRig(), s.cloth, cloth_pose, DefaultBackgroundRgb());
  ASSERT_EQ(frame.meta.truth_frame, TruthFrame::kModelCameraAxis);
  const Pose truth = *GroundTruthInModelFrame(frame.meta, s.model, s.camera, "test");
  // The model's origin is where the coloured part's centre lies on the posed cloth (to about a
  // model-camera pixel, 1.33 mm: S_in is made of pixels, the centroid here of texels).
  const Eigen::Vector3d expected =
      PoseToTransform(cloth_pose) *
      Eigen::Vector3d(s.coloured_centroid_mm.x(), s.coloured_centroid_mm.y(), 0);
  EXPECT_NEAR(truth.x_mm, expected.x(), 1.5);
  EXPECT_NEAR(truth.y_mm, expected.y(), 1.5);
  EXPECT_NEAR(truth.z_mm, expected.z(), 1.5);
  EXPECT_NEAR(RotationErrorDeg(truth, cloth_pose), 0.0, 1e-9);
  // And the model scores there, not at the cloth's own frame.
  const PreparedFrame prepared =
      PrepareFrame(DefaultRig(), frame.left_rgb, frame.right_rgb, HueOptions{});
  const FitnessEvaluator fitness(s.model, prepared, FitnessOptions{});
  EXPECT_GT(fitness.Evaluate(truth).f, fitness.Evaluate(cloth_pose).f + 0.1);
}

TEST(TruthFrameTest, AModelWithoutItsOriginCannotTakeAClothFrameTruth) {
  OffCentreScene s = MakeOffCentreScene();
  s.model.origin_px = {NAN, NAN};
  FrameMeta meta;
  meta.ground_truth = PoseFromEulerDeg(0, 0, 685, 0);
  meta.truth_frame = TruthFrame::kModelCameraAxis;
  try {
    GroundTruthInModelFrame(meta, s.model, s.camera, "No.3/fluorescent/700lx/r0");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("No.3/fluorescent/700lx/r0"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("origin_px"), std::string::npos) << e.what();
  }
}

// A refinement model with another origin (here the silhouette's: the shirt with a hole of the
// sheet's colour right of its centre) records that origin, so the truth moved into its frame is the
// spec model's truth moved by the refinement's origin_mm.
TEST(TruthFrameTest, ARefinementModelsTruthIsInItsOwnFrame) {
  PlanarCloth cloth = DemoShirt();
  const cv::Vec3b sheet = DefaultBackgroundRgb();
  const int w = cloth.texture_rgba.cols, h = cloth.texture_rgba.rows;
  cloth.texture_rgba(cv::Rect(w / 2 + 20, h / 2 - 30, 60, 60)).setTo(cv::Vec4b(sheet[0], sheet[1], sheet[2], 255));
  const ModelCamera camera = DefaultModelCamera();
  const ModelImagePair images = RenderIdealModelImages(camera, cloth, sheet);
  const PhotoModel spec = BuildPhotoModel(images.background_rgb, images.cloth_rgb, camera, ModelOptions{});
  AccurateOptions options;
  options.refine_origin = "silhouette";
  const RefinementModel refine = *BuildRefinementModel(images, camera, ModelOptions{}, options);
  ASSERT_GT(refine.origin_mm.norm(), 1.0);  // the hole moves S_in's centroid off the silhouette's
  EXPECT_NEAR(refine.model.origin_px.x, spec.origin_px.x + refine.origin_mm.x() / camera.MmPerPixelX(), 1e-9);
  EXPECT_NEAR(refine.model.origin_px.y, spec.origin_px.y + refine.origin_mm.y() / camera.MmPerPixelY(), 1e-9);
  const StereoFrame frame = RenderIdealStereoFrame(DefaultRig(), cloth, PoseFromEulerDeg(5, 10, 690, 20, 4), sheet);
  const Pose in_refine = *GroundTruthInModelFrame(frame.meta, refine.model, camera, "test");
  const Pose expected = WithModelOrigin(*GroundTruthInModelFrame(frame.meta, spec, camera, "test"), refine.origin_mm);
  EXPECT_NEAR(TranslationErrorMm(in_refine, expected), 0.0, 1e-9);
}

// A towel turned by half is the same towel: an estimate near the turned truth is measured against
// it, any other against the truth itself.
TEST(TruthFrameTest, TheNearestSymmetricTruthIsTheTurnTheEstimateIsNear) {
  const Pose truth = PoseFromEulerDeg(10, -5, 690, 30, 2);
  const Pose turned = TurnedAboutModelZ(truth, 180);
  const Pose near_turned = PoseFromEulerDeg(11, -5, 690, 210.5, 2);
  double turn = -1;
  EXPECT_NEAR(RotationErrorDeg(NearestSymmetricTruth(near_turned, truth, {{180}}, &turn), turned),
              0.0, 1e-4);
  EXPECT_EQ(turn, 180);
  EXPECT_GT(RotationErrorDeg(near_turned, NearestSymmetricTruth(near_turned, truth, {{}}, &turn)),
            170);
  EXPECT_EQ(turn, 0);
  const Pose near_truth = PoseFromEulerDeg(10, -5, 691, 31, 2);
  EXPECT_NEAR(RotationErrorDeg(NearestSymmetricTruth(near_truth, truth, {{180}}, &turn), truth), 0.0,
              1e-4);
  EXPECT_EQ(turn, 0);
}

// The renderer's truth is of the cloth's frame (the centroid of all its texels); the model's origin
// is S_in's centroid, right of it on the off-centre scene. A symmetric turn of the truth in the
// model's frame has to be the cloth turned about its own frame's origin, then moved to the model's.
TEST(TruthFrameTest, SymmetricTurnsAreAboutTheClothsFrameOrigin) {
  const OffCentreScene s = MakeOffCentreScene();
  const Pose cloth_pose = PoseFromEulerDeg(12, -8, 700, 35, 6, -4);
  StereoFrame frame = RenderIdealStereoFrame(DefaultRig(), s.cloth, cloth_pose, DefaultBackgroundRgb());
  frame.meta.symmetries_deg = {180};
  const ClothSymmetry symmetry = SymmetryInModelFrame(frame.meta, s.model, s.camera);
  ASSERT_EQ(symmetry.turns_deg, std::vector<double>{180});
  EXPECT_LT(symmetry.centre_mm.x(), -20.0);  // the cloth's centre lies left of S_in's centroid
  const Pose truth = *GroundTruthInModelFrame(frame.meta, s.model, s.camera, "test");
  // The cloth's frame turned, then moved to where the model's origin lies on the turned cloth.
  FrameMeta turned_meta = frame.meta;
  turned_meta.ground_truth = TurnedAboutModelZ(cloth_pose, 180);
  const Pose expected = *GroundTruthInModelFrame(turned_meta, s.model, s.camera, "test");
  const Pose turned = TurnedTruth(truth, 180, symmetry.centre_mm);
  EXPECT_NEAR(TranslationErrorMm(turned, expected), 0.0, 1e-9);
  EXPECT_NEAR(RotationErrorDeg(turned, expected), 0.0, 1e-6);
  // A truth given in the model's frame has no other centre to turn about than the model's origin.
  frame.meta.truth_frame = TruthFrame::kModel;
  EXPECT_EQ(SymmetryInModelFrame(frame.meta, s.model, s.camera).centre_mm, Eigen::Vector2d::Zero());
  // Nor has a cloth without symmetries.
  frame.meta.truth_frame = TruthFrame::kModelCameraAxis;
  frame.meta.symmetries_deg.clear();
  EXPECT_EQ(SymmetryInModelFrame(frame.meta, s.model, s.camera).centre_mm, Eigen::Vector2d::Zero());
}

TEST(TruthFrameTest, TruthFrameNamesRoundTrip) {
  for (TruthFrame f : {TruthFrame::kModel, TruthFrame::kModelCameraAxis})
    EXPECT_EQ(TruthFrameFromString(ToString(f), "test"), f);
  EXPECT_THROW(TruthFrameFromString("cloth", "test"), InputError);
}

}  // namespace
}  // namespace photomodel
