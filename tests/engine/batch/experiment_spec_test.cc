#include "engine/batch/experiment_spec.h"

#include <gtest/gtest.h>

#include "engine/batch/trial_expansion.h"
#include "engine/error.h"
#include "engine/optim/optimizer_factory.h"
#include "tests/engine/batch/batch_test_util.h"

namespace photomodel {
namespace {

std::string ProblemsOf(const std::string& text) {
  try {
    ParseExperimentSpec(ParseJsonText(text, "spec.json"), "spec.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentSpec, MinimalSpecGetsDefaults) {
  const ExperimentSpec s = ParseExperimentSpec(
      ParseJsonText(R"({"name": "m", "dataset": {"simulate": {}}})", "m.json"), "m.json");
  EXPECT_EQ(s.name, "m");
  EXPECT_EQ(s.trials, 10);
  EXPECT_DOUBLE_EQ(s.recognition_threshold, 0.3);
  EXPECT_FALSE(s.conditions.cloths.has_value());  // "all"
  EXPECT_EQ(s.optimizer["kind"], "ga");
  EXPECT_EQ(s.optimizer["population"], 60);
  EXPECT_EQ(s.model_reference.light_source, "fluorescent");
  EXPECT_FALSE(s.distributions.enabled);
}

TEST(ExperimentSpec, ResolvedSpecRoundTrips) {
  const ExperimentSpec s = ParseExperimentSpec(testing::SmallSpecJson(), "small.json");
  const Json resolved = ExperimentSpecToJson(s);
  const ExperimentSpec again = ParseExperimentSpec(resolved, "resolved.json");
  EXPECT_EQ(ExperimentSpecToJson(again), resolved);
  EXPECT_EQ(SpecHash(again), SpecHash(s));
  EXPECT_EQ(SpecHash(s).size(), 16u);
}

TEST(ExperimentSpec, ReportsEveryProblemWithItsPath) {
  const std::string m = ProblemsOf(R"({
    "name": "x", "dataset": {"path": "d"}, "optimizr": {},
    "optimizer": {"population": 0, "mutation_rate": 2},
    "trials": 0, "seed": -3,
    "conditions": {"cloths": ["No.1", "No.1"], "lux": [-5]},
    "pose_tolerance": {"rotation_deg": 500},
    "sweep": {"popsize": [10], "crossover_rate": [0.5, 7]},
    "fitness": {"vote_in_match": "high"},
    "distributions": {"xy": false, "angle": false}
  })");
  for (const char* expected :
       {"spec.json: optimizr: unknown key \"optimizr\" (did you mean \"optimizer\"?)",
        "optimizer.population", "optimizer.mutation_rate",
        "spec.json: trials:", "spec.json: seed:", "conditions.cloths[1]: \"No.1\" listed twice",
        "conditions.lux[0]", "pose_tolerance.rotation_deg", "unknown key \"popsize\"",
        "sweep.crossover_rate", "fitness.vote_in_match", "spec.json: distributions:"})
    EXPECT_NE(m.find(expected), std::string::npos) << "missing \"" << expected << "\" in:\n" << m;
  EXPECT_NE(m.find("problems in experiment spec spec.json"), std::string::npos) << m;
}

TEST(ExperimentSpec, MissingRequiredFields) {
  const std::string m = ProblemsOf("{}");
  EXPECT_NE(m.find("name: missing required field"), std::string::npos) << m;
  EXPECT_NE(m.find("dataset: missing required field"), std::string::npos) << m;
  EXPECT_NE(ProblemsOf("[1]").find("expected a JSON object"), std::string::npos);
}

TEST(ExperimentSpec, ImpossibleSweepCombination) {
  // Each value is fine alone; elite_count 10 with population 8 is not.
  const std::string m = ProblemsOf(R"({"name": "x", "dataset": {"simulate": {}},
      "sweep": {"population": [8, 20], "elite_count": [1, 10]}})");
  EXPECT_NE(m.find("the point elite_count=10,population=8"), std::string::npos) << m;
  EXPECT_EQ(m.find("elite_count=10,population=20"), std::string::npos) << m;
}

// Sweeping "kind" compares optimizers (bench/optimizers.json): every point must be a valid
// optimizer of its own kind, and settings foreign to a swept kind are still reported.
TEST(ExperimentSpec, OptimizerKindCanBeSwept) {
  const ExperimentSpec s = ParseExperimentSpec(ParseJsonText(R"({"name": "x", "dataset": {"simulate": {}},
      "optimizer": {"kind": "ga"}, "sweep": {"kind": ["ga", "cmaes", "grid"]}})", "a"), "a");
  const std::vector<SweepPoint> points = ExpandSweep(s);
  ASSERT_EQ(points.size(), 3u);
  for (const auto& p : points) EXPECT_NO_THROW(MakeOptimizer(JsonReader(p.optimizer, "point")));
  const std::string m = ProblemsOf(R"({"name": "x", "dataset": {"simulate": {}},
      "optimizer": {"kind": "ga", "mutation_rate": 0.01}, "sweep": {"kind": ["ga", "cmaes"]}})");
  EXPECT_NE(m.find("kind=\"cmaes\" is not a valid optimizer"), std::string::npos) << m;
}

// Named alternatives: each is a sweep point "optimizer=<name>" with its own resolved settings,
// so two settings of one kind (the paper's GA and a tuned one) and the feature peer share a run.
TEST(ExperimentSpec, NamedOptimizersAreSweepPoints) {
  const ExperimentSpec s = ParseExperimentSpec(ParseJsonText(R"({"name": "x", "dataset": {"simulate": {}},
      "optimizers": {"paper_ga": {"kind": "ga"}, "tuned_ga": {"mutation_rate": 0.05},
                     "peer": {"kind": "features"}, "cmaes": {"kind": "cmaes"}}})", "a"), "a");
  const std::vector<SweepPoint> points = ExpandSweep(s);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].name, "optimizer=cmaes");  // name order
  EXPECT_EQ(points[2].name, "optimizer=peer");
  EXPECT_EQ(points[2].optimizer["kind"], "features");
  EXPECT_EQ(points[3].optimizer["kind"], "ga");  // kind defaults to the GA
  EXPECT_EQ(points[3].optimizer["mutation_rate"], 0.05);
  EXPECT_EQ(points[3].optimizer["population"], 60);  // resolved with the defaults
  EXPECT_EQ(points[3].values, (Json{{"optimizer", "tuned_ga"}}));
  EXPECT_EQ(s.optimizer["kind"], "cmaes");  // the first that searches: the distributions' base
  // The resolved spec keeps them and parses back to the same spec.
  const Json resolved = ExperimentSpecToJson(s);
  EXPECT_FALSE(resolved.contains("sweep"));
  EXPECT_EQ(ExperimentSpecToJson(ParseExperimentSpec(resolved, "resolved.json")), resolved);
  // Trial ids end in the point's name.
  SyntheticFrameSource source(testing::SmallSourceOptions());
  ExperimentSpec resolved_spec = s;
  ResolveConditions(resolved_spec, source.Keys());
  const auto trials = ExpandTrials(resolved_spec, source.Keys());
  ASSERT_FALSE(trials.empty());
  EXPECT_NE(trials[0].trial_id.find("/optimizer=cmaes"), std::string::npos) << trials[0].trial_id;
}

TEST(ExperimentSpec, NamedOptimizersAreChecked) {
  const std::string m = ProblemsOf(R"({"name": "x", "dataset": {"simulate": {}},
      "optimizer": {"kind": "ga"},
      "optimizers": {"a b": {"kind": "ga"}, "fast": {"kind": "cmaes", "mutation_rate": 0.1},
                     "odd": {"kind": "gaa"}, "num": 3}})");
  EXPECT_NE(m.find("optimizers: give either \"optimizers\""), std::string::npos) << m;
  EXPECT_NE(m.find("optimizers.a b: \"a b\": expected letters"), std::string::npos) << m;
  EXPECT_NE(m.find("optimizers.fast"), std::string::npos) << m;
  EXPECT_NE(m.find("mutation_rate"), std::string::npos) << m;
  EXPECT_NE(m.find("optimizers.odd"), std::string::npos) << m;
  EXPECT_NE(m.find("optimizers.num: expected an object"), std::string::npos) << m;
  EXPECT_NE(ProblemsOf(R"({"name": "x", "dataset": {"simulate": {}}, "optimizers": {}})")
                .find("optimizers: expected an object of 1 to 1000 named optimizers"),
            std::string::npos);
}

TEST(ExperimentSpec, ResolveConditionsChecksTheDataset) {
  ExperimentSpec s = ParseExperimentSpec(ParseJsonText(R"({"name": "x", "dataset": {"simulate": {}},
      "conditions": {"cloths": ["No.1", "No.99"], "lux": [700, 555]}})",
                                                       "spec.json"),
                                         "spec.json");
  SyntheticFrameSource source(testing::SmallSourceOptions());
  try {
    ResolveConditions(s, source.Keys());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("conditions.cloths[1]: \"No.99\" is not in the dataset"), std::string::npos)
        << m;
    EXPECT_NE(m.find("conditions.lux[1]: \"555\" is not in the dataset"), std::string::npos) << m;
  }
  ExperimentSpec all =
      ParseExperimentSpec(ParseJsonText(R"({"name": "x", "dataset": {"simulate": {}}})", "a"), "a");
  ResolveConditions(all, source.Keys());
  EXPECT_EQ(all.conditions.cloths->size(), 3u);
  EXPECT_EQ(*all.conditions.lux, (std::vector<double>{400, 700}));
  EXPECT_EQ(*all.conditions.repeats, std::vector<int>{0});
}

}  // namespace
}  // namespace photomodel
