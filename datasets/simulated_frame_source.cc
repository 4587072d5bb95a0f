#include "datasets/simulated_frame_source.h"

namespace photomodel {

std::string SimulatedFrameSource::Describe() const {
  return "simulation (seed " + std::to_string(simulator_.settings().seed) + ", " +
         std::to_string(simulator_.Keys().size()) + " frames)";
}

}  // namespace photomodel
