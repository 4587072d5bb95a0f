#include "datasets/moving_sequence.h"

#include "engine/moving_cloth.h"

namespace photomodel {

std::vector<StereoFrame> RenderMovingSequence(StereoSimulator& simulator,
                                              const std::string& cloth_id,
                                              const Condition& condition, int frames) {
  std::vector<StereoFrame> sequence;
  const FrameKey key{cloth_id, condition, 0};
  for (int i = 0; i < frames; ++i) {
    StereoFrame frame = simulator.RenderFrameAtPose(key, MovingClothPose(i, frames), i);
    frame.meta.key.repeat = i;  // the frame's place in the sequence, for its label
    sequence.push_back(std::move(frame));
  }
  return sequence;
}

}  // namespace photomodel
