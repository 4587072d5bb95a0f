// A cloth moving under the hand cameras, rendered by the simulator: the tracking benchmark's
// sequences and `photomodel track --simulate`'s. The cloth slides 80 mm along the hand's x, 25 mm
// out and back along y, and turns 30 degrees in its plane (MovingClothPose, engine/moving_cloth.h),
// flat at the observation distance; each frame has its own noise draw.
#pragma once

#include <string>
#include <vector>

#include "datasets/stereo_simulator.h"

namespace photomodel {

// Frame `index` of a sequence of `frames` frames of `cloth_id` under `condition`, its key's repeat
// the index; with the simulator's ground truth on, its truth is its pose (in the cloth's frame, as
// every simulated truth: FrameMeta::truth_frame).
StereoFrame RenderMovingFrame(StereoSimulator& simulator, const std::string& cloth_id,
                              const Condition& condition, int index, int frames);
// All of them.
std::vector<StereoFrame> RenderMovingSequence(StereoSimulator& simulator,
                                              const std::string& cloth_id,
                                              const Condition& condition, int frames);

}  // namespace photomodel
