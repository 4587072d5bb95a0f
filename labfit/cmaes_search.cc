#include "labfit/cmaes_search.h"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace photomodel {
namespace {

// Records every evaluation's best, so the result is the best point seen, not the last champion.
struct Tracker {
  const UnitObjective* objective = nullptr;
  CmaesSearchResult result;
};

struct UnitCubeProblem {
  Tracker* tracker = nullptr;
  size_t dimensions = 0;
  pagmo::vector_double fitness(const pagmo::vector_double& u) const {
    const double value = (*tracker->objective)(u);
    ++tracker->result.evaluations;
    if (tracker->result.best.empty() || value < tracker->result.best_value) {
      tracker->result.best = u;
      tracker->result.best_value = value;
    }
    return {value};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimensions, 0.0), pagmo::vector_double(dimensions, 1.0)};
  }
};

}  // namespace

int CmaesSearchOptions::PopulationFor(size_t dimensions) const {
  if (population > 0) return std::max(5, population);
  const double n = static_cast<double>(std::max<size_t>(dimensions, 1));
  return std::max(5, 4 + static_cast<int>(std::floor(3 * std::log(n))));
}

int64_t CmaesSearchOptions::Evaluations(size_t dimensions) const {
  return static_cast<int64_t>(PopulationFor(dimensions)) * (generations + 1);
}

CmaesSearchResult MinimizeWithCmaes(const UnitObjective& objective, size_t dimensions,
                                    const CmaesSearchOptions& options,
                                    const std::function<void(const CmaesSearchResult&)>& on_generation) {
  if (dimensions == 0) throw std::invalid_argument("MinimizeWithCmaes: no dimension");
  Tracker tracker;
  tracker.objective = &objective;
  UnitCubeProblem udp{&tracker, dimensions};
  const unsigned seed = static_cast<unsigned>(options.seed ^ (options.seed >> 32));
  // The initial population: uniform in the cube from the seed (evaluated here).
  pagmo::population population(pagmo::problem(udp),
                               static_cast<pagmo::population::size_type>(options.PopulationFor(dimensions)),
                               seed);
  // ftol = xtol = 0: only the generation budget stops it (the simulator's noise is frozen by its
  // seed, so a flat stretch is real, and a tolerance stop would hide how far the search went).
  pagmo::algorithm algorithm(pagmo::cmaes(1, -1, -1, -1, -1, options.sigma0, 0, 0, true, true, seed));
  tracker.result.best_per_generation.push_back(tracker.result.best_value);
  if (on_generation) on_generation(tracker.result);
  for (int g = 1; g <= options.generations; ++g) {
    population = algorithm.evolve(population);
    tracker.result.generations = g;
    tracker.result.best_per_generation.push_back(tracker.result.best_value);
    if (on_generation) on_generation(tracker.result);
  }
  return tracker.result;
}

}  // namespace photomodel
