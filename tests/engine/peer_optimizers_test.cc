#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/optim/optimizer_factory.h"
#include "tests/engine/test_scene.h"

namespace photomodel {
namespace {

// Every optimizer kind behind the same interface: deterministic per seed, and it climbs the
// rendered scene's fitness well above its starting point.
class PeerOptimizerTest : public ::testing::TestWithParam<const char*> {};

TEST_P(PeerOptimizerTest, IsDeterministicAndClimbsTheFitness) {
  const auto& s = testing::SharedScene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  const Json settings = Json::parse(GetParam());
  auto a = MakeOptimizer(JsonReader(settings, "test"));
  auto b = MakeOptimizer(JsonReader(settings, "test"));
  const Objective f = [&](const Pose& p) { return fitness.F(p); };
  const OptimizerSummary ra = a->Maximize(f, SearchSpace::PaperDefault(), 4);
  const OptimizerSummary rb = b->Maximize(f, SearchSpace::PaperDefault(), 4);
  EXPECT_EQ(ra.best_fitness, rb.best_fitness);
  EXPECT_EQ(ra.evaluations, rb.evaluations);
  ASSERT_FALSE(ra.history.empty());
  EXPECT_GT(ra.best_fitness, ra.history.front().best_fitness);
  EXPECT_GT(ra.best_fitness, 0.5);  // far above what the empty table gives
  EXPECT_TRUE(SearchSpace::PaperDefault().Contains(ra.best_pose));
}

INSTANTIATE_TEST_SUITE_P(AllKinds, PeerOptimizerTest,
                         ::testing::Values(R"({"kind": "cmaes", "population": 20, "generations": 80})",
                                           R"({"kind": "de", "generations": 40})",
                                           R"({"kind": "pso", "generations": 40})",
                                           R"({"kind": "sga", "generations": 40})",
                                           R"({"kind": "grid", "grid_step_mm": 30, "grid_step_deg": 30})",
                                           R"({"kind": "random", "evaluations": 2000})"));

TEST(PeerOptimizerTest, BadSettingsNameTheField) {
  const Json bad = {{"kind", "cmaes"}, {"population", 2}};
  try {
    MakeOptimizer(JsonReader(bad, "o.json"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("population"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace photomodel
