#include "engine/accurate_estimator.h"

#include <chrono>

#include "engine/error.h"
#include "engine/rng.h"

namespace photomodel {

void AccurateOptions::Validate(const std::string& where) const {
  ga.Validate(where + ".ga");
  if (stages.empty()) throw InputError(where + ".stages", "expected at least one stage");
  for (size_t i = 0; i < stages.size(); ++i) {
    const std::string at = where + ".stages[" + std::to_string(i) + "]";
    if (stages[i].divisor < 1) throw InputError(at + ".divisor", "expected value >= 1");
    if (stages[i].max_generations < 0) throw InputError(at + ".max_generations", "expected value >= 0");
    if (stages[i].stall_generations < 0) throw InputError(at + ".stall_generations", "expected value >= 0");
  }
  if (candidates < 1) throw InputError(where + ".candidates", "expected value >= 1");
  if (!(distinct_mm >= 0)) throw InputError(where + ".distinct_mm", "expected value >= 0");
  if (!(distinct_deg >= 0)) throw InputError(where + ".distinct_deg", "expected value >= 0");
  refine.Validate(where + ".refine");
  if (screen_evaluations < 0) throw InputError(where + ".screen_evaluations", "expected value >= 0");
  if (!refine_model.is_null()) RefinementModelOptions(ModelOptions{}, *this);  // throws on a bad field
}

std::optional<ModelOptions> RefinementModelOptions(const ModelOptions& model, const AccurateOptions& options) {
  if (options.refine_model.is_null()) return std::nullopt;
  JsonReader(options.refine_model, "accurate", "refine_model").RequireObject();
  Json merged = ModelOptionsToJson(model);
  merged.update(options.refine_model);
  return ModelOptionsFromJson(JsonReader(merged, "accurate", "refine_model"));
}

Json AccurateOptionsToJson(const AccurateOptions& o) {
  Json ga = GaOptionsToJson(o.ga);
  ga.erase("max_generations");  // per stage
  ga.erase("stall_generations");
  Json stages = Json::array();
  for (const auto& s : o.stages)
    stages.push_back(
        {{"divisor", s.divisor}, {"max_generations", s.max_generations}, {"stall_generations", s.stall_generations}});
  return Json{{"kind", kAccurateMethodKind},      {"ga", ga},
              {"stages", stages},                 {"candidates", o.candidates},
              {"turned_candidate", o.turned_candidate}, {"distinct_mm", o.distinct_mm},
              {"distinct_deg", o.distinct_deg},   {"refine", RefineOptionsToJson(o.refine)},
              {"screen_evaluations", o.screen_evaluations}, {"refine_model", o.refine_model},
              {"feature_seed", o.feature_seed ? FeaturePoseSettingsToJson(*o.feature_seed) : Json(nullptr)}};
}

AccurateOptions AccurateOptionsFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"kind", "ga", "stages", "candidates", "turned_candidate", "distinct_mm", "distinct_deg",
                       "refine", "screen_evaluations", "refine_model", "feature_seed"});
  AccurateOptions o;
  if (r.Has("ga")) {
    const JsonReader ga = r.Child("ga");
    for (const char* key : {"max_generations", "stall_generations"})
      if (ga.Has(key)) ga.Fail(key, "set per stage in \"stages\"");
    o.ga = GaOptionsFromJson(ga);
  }
  if (r.Has("stages")) {
    const JsonReader stages = r.ArrayMember("stages");
    o.stages.clear();
    for (size_t i = 0; i < stages.ArraySize(); ++i) {
      const JsonReader s = stages.Element(i);
      s.RejectUnknownKeys({"divisor", "max_generations", "stall_generations"});
      o.stages.push_back({s.IntegerIn("divisor", 1, 1000000), s.IntegerIn("max_generations", 0, 1000000),
                          s.IntegerIn("stall_generations", 0, 1000000, 0)});
    }
  }
  o.candidates = r.IntegerIn("candidates", 1, 1000, o.candidates);
  o.turned_candidate = r.Bool("turned_candidate", o.turned_candidate);
  o.distinct_mm = r.NumberIn("distinct_mm", 0, NAN, o.distinct_mm);
  o.distinct_deg = r.NumberIn("distinct_deg", 0, 180, o.distinct_deg);
  if (r.Has("refine")) o.refine = RefineOptionsFromJson(r.Child("refine"));
  o.screen_evaluations = r.IntegerIn("screen_evaluations", 0, 100000000, o.screen_evaluations);
  if (r.json().contains("refine_model")) {  // null is a value here: the spec's model
    o.refine_model = r.json()["refine_model"];
    if (!o.refine_model.is_null()) ModelOptionsFromJson(r.Child("refine_model"));  // names a bad field
  }
  if (r.json().contains("feature_seed")) {  // null or false: none; true: the peer's defaults
    const Json& f = r.json()["feature_seed"];
    if (f.is_null() || f == false) {
      o.feature_seed.reset();
    } else if (!f.is_boolean()) {
      const JsonReader settings = r.Child("feature_seed");
      settings.RejectUnknownKeys({"features", "max_features", "ratio", "ransac_threshold_px", "min_inliers"});
      o.feature_seed = FeaturePoseSettingsFromJson(settings);
    }
  }
  o.Validate(r.Where());
  return o;
}

RefineResult RefineBest(const FitnessEvaluator& fitness, const std::vector<Pose>& starts,
                        const RefineOptions& options) {
  const Objective continuous = [&](const Pose& p) { return fitness.EvaluateContinuous(p).f; };
  RefineResult best;
  best.fitness = -1e300;
  int64_t evaluations = 0;
  for (const Pose& start : starts) {
    const RefineResult r = RefinePose(continuous, start, options);
    evaluations += r.evaluations;
    if (r.fitness > best.fitness) best = r;
  }
  best.evaluations = evaluations;
  return best;
}

EstimateResult EstimateAccurate(const AccurateInput& input, const AccurateOptions& options, uint64_t seed) {
  options.Validate("accurate");
  const FitnessEvaluator& fitness = input.fitness;
  const SearchSpace& space = input.space;
  const auto start = std::chrono::steady_clock::now();
  EstimateResult result;
  OptimizerSummary& summary = result.summary;
  std::vector<Pose> population;
  for (const Pose& p : input.seeds) population.push_back(CanonicalPose(p));  // the first stage's seeds
  for (size_t i = 0; i < options.stages.size(); ++i) {
    const AccurateStage& stage = options.stages[i];
    GaOptions ga_options = options.ga;
    ga_options.max_generations = stage.max_generations;
    ga_options.stall_generations = stage.stall_generations;
    GeneticAlgorithm ga(ga_options);
    ga.SetInitialPoses(population);  // the previous stage's population, rescored on the finer model
    const ModelSubset subset = fitness.Subset(stage.divisor);
    const OptimizerSummary s = ga.Maximize([&](const Pose& p) { return fitness.Evaluate(p, subset).f; }, space,
                                           DeriveSeed(seed, "stage" + std::to_string(i)));
    population = ga.FinalPopulation();  // fittest first
    for (GenerationRecord g : s.history) {
      g.generation += summary.generations + (i > 0 ? 1 : 0);
      g.evaluations += summary.evaluations;
      summary.history.push_back(g);
    }
    summary.generations += s.generations + (i > 0 ? 1 : 0);
    summary.evaluations += s.evaluations;
    summary.termination = s.termination;
  }

  // Distinct starts: the GA's best, its half turn, and the next fittest poses unlike those.
  std::vector<Pose> starts;
  auto distinct = [&](const Pose& p) {
    for (const Pose& q : starts)
      if (TranslationErrorMm(p, q) <= options.distinct_mm && RotationErrorDeg(p, q) <= options.distinct_deg)
        return false;
    return true;
  };
  int from_population = 0;
  for (const Pose& p : population) {
    if (from_population >= options.candidates) break;
    if (!distinct(p)) continue;
    starts.push_back(p);
    ++from_population;
    if (from_population == 1 && options.turned_candidate) starts.push_back(CanonicalPose(TurnedAboutModelZ(p, 180)));
  }
  for (const Pose& p : input.seeds)  // the peer's pose, even where the GA moved away from it
    if (distinct(CanonicalPose(p))) starts.push_back(CanonicalPose(p));
  RefineResult refined;
  if (options.screen_evaluations > 0 && options.screen_evaluations < options.refine.max_evaluations) {
    RefineOptions screen = options.refine;
    screen.max_evaluations = options.screen_evaluations;
    const RefineResult best = RefineBest(input.refine_fitness, starts, screen);
    RefineOptions rest = options.refine;
    rest.max_evaluations -= options.screen_evaluations;
    refined = RefineBest(input.refine_fitness, {best.pose}, rest);
    refined.evaluations += best.evaluations;
  } else {
    refined = RefineBest(input.refine_fitness, starts, options.refine);
  }
  summary.evaluations += refined.evaluations;
  summary.best_pose = refined.pose;
  summary.best_fitness = refined.fitness;
  result.best = fitness.Evaluate(summary.best_pose);
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace photomodel
