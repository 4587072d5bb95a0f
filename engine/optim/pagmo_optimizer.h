// Established optimizers from pagmo2 (Debian libpagmo-dev) behind the engine's Optimizer
// interface, on the same fitness and search space: CMA-ES, differential evolution, particle swarm
// and pagmo's simple GA. The pose box is mapped to the unit cube so step sizes mean the same
// thing in every dimension. pagmo draws its own random numbers (std::mt19937 and the standard
// library's distributions), seeded from ours: deterministic per seed on one standard library.
#pragma once

#include <string>

#include "engine/optim/optimizer.h"

namespace photomodel {

enum class PagmoAlgorithm { kCmaes, kDe, kPso, kSga };
std::string ToString(PagmoAlgorithm algorithm);

struct PagmoOptions {
  PagmoAlgorithm algorithm = PagmoAlgorithm::kCmaes;
  int population = 60;        // individuals (particles, vectors)
  int generations = 200;      // evolve() steps; evaluations ~= population x (generations + 1)
  double sigma0 = 0.3;        // CMA-ES initial step in unit-cube coordinates
  int stall_generations = 60; // stop when the best has not improved for this many (0: never)
  void Validate(const std::string& where) const;
};
PagmoOptions PagmoOptionsFromJson(const JsonReader& reader, PagmoAlgorithm algorithm);

class PagmoOptimizer : public Optimizer {
 public:
  explicit PagmoOptimizer(PagmoOptions options);
  std::string Name() const override { return ToString(options_.algorithm); }
  OptimizerSummary Maximize(const Objective& objective, const SearchSpace& space, uint64_t seed,
                            const GenerationCallback& callback = {}) override;
  Json SettingsJson() const override;

 private:
  PagmoOptions options_;
};

}  // namespace photomodel
