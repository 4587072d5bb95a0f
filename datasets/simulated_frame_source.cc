#include "datasets/simulated_frame_source.h"

#include "engine/batch/manifest.h"
#include "engine/error.h"
#include "engine/rng.h"

namespace photomodel {

// The hash of every resolved setting (a preset spelled out) is part of the description, which
// the run's dataset hash covers: a spec that names a preset stays the same text when the preset's
// file changes, and its frames must not then count as the same dataset (resume, report --compare).
std::string SimulatedFrameSource::Describe() const {
  const SimulationSettings& settings = simulator_.settings();
  return "simulation (seed " + std::to_string(settings.seed) + ", " +
         std::to_string(simulator_.Keys().size()) + " frames, settings " +
         HexHash(HashString(SimulationSettingsToJson(settings).dump())).substr(0, 12) + ")";
}

std::unique_ptr<SimulatedFrameSource> MakeSimulatedFrameSource(SimulationSettings settings,
                                                               const JsonReader& where) {
  try {
    return std::make_unique<SimulatedFrameSource>(std::move(settings));
  } catch (const InputError& e) {
    where.Fail("", e.what());
  }
}

}  // namespace photomodel
