// Coarse-to-fine full search: the paper's "full search" (Sect. 3.5) made affordable. Stage 1
// scans a grid over x, y and the in-plane angle at mid depth and zero tilt (where the fitness is
// sharp); stage 2 refines the best grid point in all six dimensions by a compass (pattern)
// search whose steps halve until they reach the search's resolution.
#pragma once

#include "engine/optim/optimizer.h"

namespace photomodel {

struct CoarseToFineOptions {
  double grid_step_mm = 15.0;      // stage 1 x-y step
  double grid_step_deg = 10.0;     // stage 1 in-plane angle step
  double min_step_fraction = 1.0 / 4096;  // stage 2 stops at this fraction of each range
  void Validate(const std::string& where) const;
};

class CoarseToFineSearch : public Optimizer {
 public:
  explicit CoarseToFineSearch(CoarseToFineOptions options = {});
  std::string Name() const override { return "grid"; }
  OptimizerSummary Maximize(const Objective& objective, const SearchSpace& space, uint64_t seed,
                            const GenerationCallback& callback = {}) override;
  Json SettingsJson() const override;

 private:
  CoarseToFineOptions options_;
};

}  // namespace photomodel
