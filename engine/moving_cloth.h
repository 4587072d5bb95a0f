// A synthetic moving-cloth sequence for tracking tests and benchmarks: the demo shirt sliding and
// turning under the hand cameras, rendered by the ideal renderer.
#pragma once

#include <vector>

#include "engine/frame_source.h"

namespace photomodel {

// Frame i of n: x from -40 to +40 mm, y along a half sine of 25 mm, in-plane angle 0 to 30 deg,
// at the observation depth.
Pose MovingClothPose(int i, int n);
std::vector<StereoFrame> RenderMovingCloth(int frames);

}  // namespace photomodel
