#include "engine/moving_cloth.h"

#include <cmath>

#include "engine/synthetic_scene.h"

namespace photomodel {

Pose MovingClothPose(int i, int n) {
  const double t = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
  return PoseFromEulerDeg(-40 + 80 * t, 25 * std::sin(M_PI * t), kObservationDistanceMm, 30 * t);
}

std::vector<StereoFrame> RenderMovingCloth(int frames) {
  const StereoRig rig = DefaultRig();
  const PlanarCloth shirt = DemoShirt();
  std::vector<StereoFrame> sequence;
  for (int i = 0; i < frames; ++i) {
    StereoFrame f = RenderIdealStereoFrame(rig, shirt, MovingClothPose(i, frames), DefaultBackgroundRgb());
    f.meta.key.repeat = i;
    sequence.push_back(std::move(f));
  }
  return sequence;
}

}  // namespace photomodel
