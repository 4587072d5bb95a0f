#include "engine/optim/optimizer_factory.h"

#include "engine/optim/coarse_to_fine.h"
#include "engine/optim/genetic_algorithm.h"
#include "engine/optim/pagmo_optimizer.h"
#include "engine/optim/random_search.h"

namespace photomodel {

std::vector<std::string> OptimizerKinds() { return {"ga", "random", "grid", "cmaes", "de", "pso", "sga"}; }

std::unique_ptr<Optimizer> MakeOptimizer(const JsonReader& r) {
  const std::string kind = r.String("kind", "ga");
  if (kind == "ga") return std::make_unique<GeneticAlgorithm>(GaOptionsFromJson(r));
  if (kind == "random") {
    r.RejectUnknownKeys({"kind", "evaluations", "batch"});
    RandomSearchOptions o;
    if (r.Has("evaluations")) o.evaluations = static_cast<int64_t>(r.NumberIn("evaluations", 1, 1e12));
    o.batch = r.IntegerIn("batch", 1, 1000000, o.batch);
    return std::make_unique<RandomSearch>(o);
  }
  if (kind == "grid") {
    r.RejectUnknownKeys({"kind", "grid_step_mm", "grid_step_deg", "min_step_fraction"});
    CoarseToFineOptions o;
    o.grid_step_mm = r.NumberIn("grid_step_mm", 1e-6, NAN, o.grid_step_mm);
    o.grid_step_deg = r.NumberIn("grid_step_deg", 1e-6, 180, o.grid_step_deg);
    o.min_step_fraction = r.NumberIn("min_step_fraction", 1e-12, 0.999, o.min_step_fraction);
    return std::make_unique<CoarseToFineSearch>(o);
  }
  for (PagmoAlgorithm a : {PagmoAlgorithm::kCmaes, PagmoAlgorithm::kDe, PagmoAlgorithm::kPso, PagmoAlgorithm::kSga})
    if (kind == ToString(a)) return std::make_unique<PagmoOptimizer>(PagmoOptionsFromJson(r, a));
  std::string message = "unknown optimizer kind \"" + kind + "\", expected one of:";
  for (const auto& k : OptimizerKinds()) message += " " + k;
  if (auto near = NearestName(kind, OptimizerKinds())) message += " (did you mean \"" + *near + "\"?)";
  r.Fail("kind", message);
}

}  // namespace photomodel
