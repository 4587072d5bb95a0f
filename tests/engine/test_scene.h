// A shared synthetic scene for engine tests: the demo shirt rendered by the ideal renderer with
// the default rig, and its photo-model. Built once per test binary.
#pragma once

#include "engine/fitness.h"
#include "engine/photo_model.h"
#include "engine/rng.h"
#include "engine/synthetic_scene.h"

namespace photomodel::testing {

struct TestScene {
  StereoRig rig;
  PhotoModel model;
  Pose truth;
  StereoFrame frame;
  PreparedFrame prepared;
};

inline const TestScene& SharedScene() {
  static const TestScene scene = [] {
    TestScene s;
    s.rig = DefaultRig();
    const PlanarCloth shirt = DemoShirt();
    const ModelImagePair images = RenderIdealModelImages(DefaultModelCamera(), shirt, DefaultBackgroundRgb());
    s.model = BuildPhotoModel(images.background_rgb, images.cloth_rgb, DefaultModelCamera(), ModelOptions{});
    s.truth = PoseFromEulerDeg(15, -10, kObservationDistanceMm, 25);
    s.frame = RenderIdealStereoFrame(s.rig, shirt, s.truth, DefaultBackgroundRgb());
    s.prepared = PrepareFrame(s.rig, s.frame.left_rgb, s.frame.right_rgb, HueOptions{});
    return s;
  }();
  return scene;
}

// A pose within +-spread_mm of `center` on each axis, tilted up to about 17 deg, at any in-plane
// angle: the poses on which fast paths are compared with their references.
inline Pose RandomPoseNear(Rng& rng, const Pose& center, double spread_mm) {
  Pose p = center;
  p.x_mm += rng.Uniform(-spread_mm, spread_mm);
  p.y_mm += rng.Uniform(-spread_mm, spread_mm);
  p.z_mm += rng.Uniform(-spread_mm, spread_mm);
  p.e1 = rng.Uniform(-0.3, 0.3);
  p.e2 = rng.Uniform(-0.3, 0.3);
  p.e3 = rng.Uniform(-1, 1);
  return p;
}

}  // namespace photomodel::testing
