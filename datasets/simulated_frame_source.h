// A FrameSource that renders frames on demand with the stereo simulator. Deterministic: the same
// settings and key give the same bytes, whatever the order or thread. Keys() lists the configured
// frames; LoadFrame and LoadModelImages also render any other (cloth, known light source, valid
// lux, repeat), so sweeps need no re-configuration.
#pragma once

#include <memory>

#include "datasets/stereo_simulator.h"
#include "engine/frame_source.h"
#include "engine/json_reader.h"

namespace photomodel {

class SimulatedFrameSource : public FrameSource {
 public:
  explicit SimulatedFrameSource(SimulationSettings settings) : simulator_(std::move(settings)) {}

  std::string Describe() const override;
  const StereoRig& Rig() const override { return simulator_.Rig(); }
  const ModelCamera& GetModelCamera() const override { return simulator_.GetModelCamera(); }
  std::vector<FrameKey> Keys() const override { return simulator_.Keys(); }
  StereoFrame LoadFrame(const FrameKey& key) override { return simulator_.RenderFrame(key); }
  ModelImagePair LoadModelImages(const std::string& cloth_id, const Condition& condition) override {
    return simulator_.RenderModelImages(cloth_id, condition);
  }

  StereoSimulator& simulator() { return simulator_; }

 private:
  StereoSimulator simulator_;
};

// The source for settings read from `where` (a simulate object): an error the simulator finds while
// setting up (a lamp spectrum it cannot load, a one-push under a light the lab lacks) is named with
// that file and path, as the settings' own errors are.
std::unique_ptr<SimulatedFrameSource> MakeSimulatedFrameSource(SimulationSettings settings,
                                                               const JsonReader& where);

}  // namespace photomodel
