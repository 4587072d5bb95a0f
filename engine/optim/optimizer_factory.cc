#include "engine/optim/optimizer_factory.h"

#include "engine/optim/genetic_algorithm.h"
#include "engine/optim/random_search.h"

namespace photomodel {

std::vector<std::string> OptimizerKinds() { return {"ga", "random"}; }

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
  std::string message = "unknown optimizer kind \"" + kind + "\", expected one of:";
  for (const auto& k : OptimizerKinds()) message += " " + k;
  if (auto near = NearestName(kind, OptimizerKinds())) message += " (did you mean \"" + *near + "\"?)";
  r.Fail("kind", message);
}

}  // namespace photomodel
