// Uniform random sampling of the search space: the floor every other optimizer must beat.
#pragma once

#include "engine/optim/optimizer.h"

namespace photomodel {

struct RandomSearchOptions {
  int64_t evaluations = 12000;
  int batch = 60;  // samples per "generation" in the history
  void Validate(const std::string& where) const;
};

class RandomSearch : public Optimizer {
 public:
  explicit RandomSearch(RandomSearchOptions options = {});
  std::string Name() const override { return "random"; }
  OptimizerSummary Maximize(const Objective& objective, const SearchSpace& space, uint64_t seed,
                            const GenerationCallback& callback = {}) override;
  Json SettingsJson() const override;

 private:
  RandomSearchOptions options_;
};

}  // namespace photomodel
