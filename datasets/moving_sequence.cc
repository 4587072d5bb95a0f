#include "datasets/moving_sequence.h"

#include "engine/moving_cloth.h"

namespace photomodel {

StereoFrame RenderMovingFrame(StereoSimulator& simulator, const std::string& cloth_id,
                              const Condition& condition, int index, int frames) {
  StereoFrame frame = simulator.RenderFrameAtPose(FrameKey{cloth_id, condition, 0},
                                                  MovingClothPose(index, frames), index);
  frame.meta.key.repeat = index;  // the frame's place in the sequence, for its label
  return frame;
}

std::vector<StereoFrame> RenderMovingSequence(StereoSimulator& simulator,
                                              const std::string& cloth_id,
                                              const Condition& condition, int frames) {
  std::vector<StereoFrame> sequence;
  for (int i = 0; i < frames; ++i)
    sequence.push_back(RenderMovingFrame(simulator, cloth_id, condition, i, frames));
  return sequence;
}

}  // namespace photomodel
