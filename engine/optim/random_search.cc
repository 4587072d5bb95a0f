#include "engine/optim/random_search.h"

#include <chrono>

#include "engine/error.h"
#include "engine/rng.h"

namespace photomodel {

void RandomSearchOptions::Validate(const std::string& where) const {
  if (evaluations < 1) throw InputError(where + ".evaluations", "expected value >= 1");
  if (batch < 1) throw InputError(where + ".batch", "expected value >= 1");
}

RandomSearch::RandomSearch(RandomSearchOptions options) : options_(options) {
  options_.Validate("random");
}

Json RandomSearch::SettingsJson() const {
  return Json{{"kind", "random"}, {"evaluations", options_.evaluations}, {"batch", options_.batch}};
}

OptimizerSummary RandomSearch::Maximize(const Objective& objective, const SearchSpace& space,
                                        uint64_t seed, const GenerationCallback& callback) {
  space.Validate("search space");
  const auto start = std::chrono::steady_clock::now();
  Rng rng(seed);
  OptimizerSummary summary;
  summary.termination = TerminationReason::kMaxEvaluations;
  double batch_sum = 0;
  int in_batch = 0;
  while (summary.evaluations < options_.evaluations) {
    Pose p;
    for (int g = 0; g < Pose::kDimensions; ++g) p[g] = rng.Uniform(space.lower[g], space.upper[g]);
    p = CanonicalPose(p);
    const double f = objective(p);
    summary.evaluations++;
    batch_sum += f;
    if (f > summary.best_fitness) {
      summary.best_fitness = f;
      summary.best_pose = p;
    }
    if (++in_batch == options_.batch || summary.evaluations == options_.evaluations) {
      GenerationRecord record{summary.generations, summary.evaluations, summary.best_fitness,
                              batch_sum / in_batch};
      summary.history.push_back(record);
      batch_sum = 0;
      in_batch = 0;
      if (callback && callback(GenerationInfo{record, summary.best_pose}) == CallbackResult::kStop) {
        summary.termination = TerminationReason::kCallbackStop;
        break;
      }
      summary.generations++;
    }
  }
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace photomodel
