#include "engine/optim/pagmo_optimizer.h"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <chrono>

#include "engine/error.h"

namespace photomodel {
namespace {

// pagmo minimizes over a box: -F over the unit cube mapped onto the pose search space.
struct PoseProblem {
  const Objective* objective = nullptr;
  SearchSpace space;
  pagmo::vector_double fitness(const pagmo::vector_double& u) const {
    Pose p;
    for (int g = 0; g < Pose::kDimensions; ++g)
      p[g] = space.lower[g] + (space.upper[g] - space.lower[g]) * u[g];
    return {-(*objective)(CanonicalPose(p))};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(Pose::kDimensions, 0.0), pagmo::vector_double(Pose::kDimensions, 1.0)};
  }
};

pagmo::algorithm MakeAlgorithm(const PagmoOptions& o, unsigned seed) {
  // One generation per evolve() call, so we can record history and apply our stop rule; the
  // algorithms with internal state (CMA-ES, PSO) keep it between calls ("memory").
  switch (o.algorithm) {
    case PagmoAlgorithm::kCmaes:
      return pagmo::algorithm(pagmo::cmaes(1, -1, -1, -1, -1, o.sigma0, 0, 0, true, true, seed));
    case PagmoAlgorithm::kDe:
      return pagmo::algorithm(pagmo::de(1, 0.8, 0.9, 2, 0, 0, seed));
    case PagmoAlgorithm::kPso:
      return pagmo::algorithm(pagmo::pso(1, 0.7298, 2.05, 2.05, 0.5, 5, 2, 4, true, seed));
    case PagmoAlgorithm::kSga:
      return pagmo::algorithm(pagmo::sga(1, 0.9, 1.0, 0.02, 1.0, 2, "exponential", "polynomial",
                                         "tournament", seed));
  }
  throw std::logic_error("unknown pagmo algorithm");
}

}  // namespace

std::string ToString(PagmoAlgorithm a) {
  switch (a) {
    case PagmoAlgorithm::kCmaes: return "cmaes";
    case PagmoAlgorithm::kDe: return "de";
    case PagmoAlgorithm::kPso: return "pso";
    case PagmoAlgorithm::kSga: return "sga";
  }
  return "?";
}

void PagmoOptions::Validate(const std::string& where) const {
  const int min_population = algorithm == PagmoAlgorithm::kCmaes ? 5 : algorithm == PagmoAlgorithm::kDe ? 7 : 2;
  if (population < min_population || population > 100000)
    throw InputError(where + ".population", "expected " + std::to_string(min_population) +
                                                " <= value <= 100000 for " + ToString(algorithm));
  if (generations < 0) throw InputError(where + ".generations", "expected value >= 0");
  if (!(sigma0 > 0 && sigma0 <= 1)) throw InputError(where + ".sigma0", "expected 0 < value <= 1");
  if (stall_generations < 0) throw InputError(where + ".stall_generations", "expected value >= 0");
}

PagmoOptions PagmoOptionsFromJson(const JsonReader& r, PagmoAlgorithm algorithm) {
  r.RejectUnknownKeys({"kind", "population", "generations", "sigma0", "stall_generations"});
  PagmoOptions o;
  o.algorithm = algorithm;
  o.population = r.IntegerIn("population", 2, 100000, o.population);
  o.generations = r.IntegerIn("generations", 0, 10000000, o.generations);
  o.sigma0 = r.NumberIn("sigma0", 1e-9, 1, o.sigma0);
  o.stall_generations = r.IntegerIn("stall_generations", 0, 10000000, o.stall_generations);
  o.Validate(r.Where());
  return o;
}

PagmoOptimizer::PagmoOptimizer(PagmoOptions options) : options_(options) {
  options_.Validate(ToString(options_.algorithm));
}

Json PagmoOptimizer::SettingsJson() const {
  return Json{{"kind", ToString(options_.algorithm)},
              {"population", options_.population},
              {"generations", options_.generations},
              {"sigma0", options_.sigma0},
              {"stall_generations", options_.stall_generations}};
}

OptimizerSummary PagmoOptimizer::Maximize(const Objective& objective, const SearchSpace& space,
                                          uint64_t seed, const GenerationCallback& callback) {
  space.Validate("search space");
  const auto start = std::chrono::steady_clock::now();
  PoseProblem udp;
  udp.objective = &objective;
  udp.space = space;
  const unsigned pagmo_seed = static_cast<unsigned>(seed ^ (seed >> 32));
  pagmo::population population(pagmo::problem(udp), static_cast<pagmo::population::size_type>(options_.population),
                               pagmo_seed);
  pagmo::algorithm algorithm = MakeAlgorithm(options_, pagmo_seed);
  OptimizerSummary summary;
  summary.termination = TerminationReason::kMaxGenerations;
  int stall = 0;
  for (int generation = 0;; ++generation) {
    const auto& f = population.get_f();
    double sum = 0;
    for (const auto& v : f) sum += -v[0];
    const double best = -population.champion_f()[0];
    stall = best > summary.best_fitness + 1e-12 ? 0 : stall + 1;
    if (best > summary.best_fitness) {
      summary.best_fitness = best;
      const auto x = population.champion_x();
      for (int g = 0; g < Pose::kDimensions; ++g)
        summary.best_pose[g] = space.lower[g] + (space.upper[g] - space.lower[g]) * x[g];
      summary.best_pose = CanonicalPose(summary.best_pose);
    }
    summary.evaluations = static_cast<int64_t>(population.get_problem().get_fevals());
    summary.generations = generation;
    GenerationRecord record{generation, summary.evaluations, summary.best_fitness,
                            sum / static_cast<double>(f.size())};
    summary.history.push_back(record);
    if (callback && callback(GenerationInfo{record, summary.best_pose}) == CallbackResult::kStop) {
      summary.termination = TerminationReason::kCallbackStop;
      break;
    }
    if (generation >= options_.generations) break;
    if (options_.stall_generations > 0 && stall >= options_.stall_generations) {
      summary.termination = TerminationReason::kStalled;
      break;
    }
    population = algorithm.evolve(population);
  }
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace photomodel
