// Bounded, seeded minimisation of an expensive function over the unit cube [0, 1]^n with pagmo's
// CMA-ES (Hansen 2006; pagmo::cmaes with force_bounds, one generation per evolve() so a stop rule
// and progress can run between generations, as engine/optim/pagmo_optimizer.cc does for poses).
// The result is the best point ever evaluated: CMA-ES is not elitist.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace photomodel {

struct CmaesSearchOptions {
  int population = 0;   // lambda; 0: Hansen's default 4 + floor(3 ln n), at least 5 (pagmo's minimum)
  int generations = 12; // evolve() steps after the initial population
  double sigma0 = 0.3;  // initial step in unit-cube coordinates
  uint64_t seed = 2019;
  int PopulationFor(size_t dimensions) const;
  // Evaluations the search will make: population x (generations + 1).
  int64_t Evaluations(size_t dimensions) const;
};

struct CmaesSearchResult {
  std::vector<double> best;  // unit-cube coordinates
  double best_value = 0;
  int64_t evaluations = 0;
  int generations = 0;
  std::vector<double> best_per_generation;  // best value so far after each generation
};

using UnitObjective = std::function<double(const std::vector<double>& u)>;
// `on_generation` (may be empty) sees the result so far after each generation.
CmaesSearchResult MinimizeWithCmaes(const UnitObjective& objective, size_t dimensions,
                                    const CmaesSearchOptions& options,
                                    const std::function<void(const CmaesSearchResult&)>& on_generation = {});

}  // namespace photomodel
