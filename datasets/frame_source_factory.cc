#include "datasets/frame_source_factory.h"

#include <filesystem>

#include "datasets/dataset_frame_source.h"
#include "datasets/simulated_frame_source.h"
#include "engine/error.h"

namespace photomodel {

std::unique_ptr<FrameSource> OpenFrameSource(const JsonReader& spec, const std::string& base_dir) {
  spec.RejectUnknownKeys({"path", "simulate"});
  const bool has_path = spec.Has("path"), has_simulate = spec.Has("simulate");
  if (has_path == has_simulate)
    spec.Fail("",
              "expected exactly one of \"path\" (a dataset directory) or \"simulate\" (simulation "
              "settings)");
  if (has_path) {
    std::filesystem::path dir = spec.String("path");
    if (dir.is_relative() && !base_dir.empty()) dir = std::filesystem::path(base_dir) / dir;
    return std::make_unique<DatasetFrameSource>(dir.string());
  }
  const JsonReader simulate = spec.Child("simulate");
  return MakeSimulatedFrameSource(SimulationSettingsFromJson(simulate, base_dir), simulate);
}

}  // namespace photomodel
