// What a simulated lab predicts for a measured table: per cell, the fitness F of Eq. (2)-(4) at the
// frame's true pose (the simulator records it), with each cloth's photo-model made under the model
// reference condition as an experiment makes it. No GA runs: the GA's best is near F at the truth
// when it recognises the cloth, and one evaluation per frame instead of ~6000 keeps a lab fit to
// hundreds of simulated labs (docs/lab_fit.md says what this leaves out).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/batch/thread_pool.h"
#include "engine/fitness_options.h"
#include "engine/frame_source.h"
#include "engine/photo_model.h"
#include "reports/fitness_cells.h"

namespace photomodel {

struct LabEvaluationOptions {
  Condition model_reference{"fluorescent", 700};  // the paper's "ordinary illumination"
  ModelOptions model;
  FitnessOptions fitness;
  int repeats = 1;  // frames per cell (repeats 0..n-1), F averaged over them
  int jobs = 1;     // worker threads per evaluation (over cloths)
  std::string base_dir;  // resolves relative paths in the simulate object
};

// Throws InputError unless the simulator knows every cell's light source and cloth and the model
// reference's light source under `simulate`: a table the lab cannot simulate is refused up front.
// `source` names the settings in messages.
void CheckPredictable(const Json& simulate, const FitnessGrid& cells,
                      const LabEvaluationOptions& options, const std::string& source = "simulate");

class LabEvaluator {
 public:
  explicit LabEvaluator(LabEvaluationOptions options);
  const LabEvaluationOptions& options() const { return options_; }

  // F at the true pose of every cell of `cells` (their values are ignored), in their order, for
  // the lab `simulate` (a "simulate" settings object). `on_frame` (may be empty) is called after
  // each rendered frame, from a worker thread. Throws InputError on settings the simulator refuses
  // or on a cell whose light source it does not know.
  // A lab whose model photo of a cloth yields no photo-model (no pixel differs in hue from the
  // background: a white balance that greys the cloth out) cannot recognise that cloth: its cells
  // get F = 0, the cloth is listed in `without_model` (if given), and no frame is rendered for it.
  FitnessGrid Predict(const Json& simulate, const FitnessGrid& cells,
                      const std::function<void()>& on_frame = {},
                      std::vector<std::string>* without_model = nullptr) const;

 private:
  LabEvaluationOptions options_;
  std::unique_ptr<ThreadPool> pool_;
};

}  // namespace photomodel
