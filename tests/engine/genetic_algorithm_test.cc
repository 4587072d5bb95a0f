#include "engine/optim/genetic_algorithm.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "engine/error.h"
#include "engine/estimator.h"
#include "engine/optim/random_search.h"
#include "tests/engine/test_scene.h"

namespace photomodel {
namespace {

TEST(GeneticAlgorithmTest, DecodesGenesOntoTheSearchRange) {
  EXPECT_DOUBLE_EQ(GeneticAlgorithm::DecodeGene(0, 12, false, -150, 150), -150);
  EXPECT_DOUBLE_EQ(GeneticAlgorithm::DecodeGene(4095, 12, false, -150, 150), 150);
  EXPECT_NEAR(GeneticAlgorithm::DecodeGene(2048, 12, false, 0, 4095), 2048, 1e-9);
  // Gray code 0b110 is binary 0b100.
  EXPECT_NEAR(GeneticAlgorithm::DecodeGene(6, 3, true, 0, 7), 4, 1e-12);
}

TEST(GeneticAlgorithmTest, MaximizesASmoothFunctionAndIsDeterministic) {
  const Pose target{10, -20, 700, 0.05, -0.05, 0.3};
  const Objective f = [&](const Pose& p) {
    double d = 0;
    for (int i = 0; i < 3; ++i) d += std::pow((p[i] - target[i]) / 100.0, 2);
    for (int i = 3; i < 6; ++i) d += std::pow(p[i] - target[i], 2);
    return -d;
  };
  GeneticAlgorithm ga;
  const OptimizerSummary a = ga.Maximize(f, SearchSpace::PaperDefault(), 42);
  const OptimizerSummary b = ga.Maximize(f, SearchSpace::PaperDefault(), 42);
  EXPECT_EQ(a.best_fitness, b.best_fitness);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(ToString(a.best_pose), ToString(b.best_pose));
  EXPECT_GT(a.best_fitness, -1e-3);
  ASSERT_FALSE(a.history.empty());
  for (size_t i = 1; i < a.history.size(); ++i)  // elitism: the best never gets worse
    EXPECT_GE(a.history[i].best_fitness, a.history[i - 1].best_fitness);
}

TEST(GeneticAlgorithmTest, CallbackCanStopTheSearch) {
  GeneticAlgorithm ga;
  int calls = 0;
  const OptimizerSummary s = ga.Maximize([](const Pose& p) { return -std::abs(p.x_mm); },
                                         SearchSpace::PaperDefault(), 1, [&](const GenerationInfo&) {
                                           return ++calls == 5 ? CallbackResult::kStop : CallbackResult::kContinue;
                                         });
  EXPECT_EQ(s.termination, TerminationReason::kCallbackStop);
  EXPECT_EQ(calls, 5);
}

TEST(GeneticAlgorithmTest, InvalidOptionsAreRejectedWithTheField) {
  GaOptions o;
  o.population = 1;
  try {
    GeneticAlgorithm ga(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ga.population"), std::string::npos);
  }
}

// The acceptance test: the paper's population and bit width on rendered pairs near the
// observation pose find the fitness peak for >= 9 of 10 seeds.
TEST(GeneticAlgorithmTest, FindsThePeakOnRenderedPairsForNineOfTenSeeds) {
  const auto& s = testing::SharedScene();
  const FitnessEvaluator fitness(s.model, s.prepared, FitnessOptions{});
  const double at_truth = fitness.F(s.truth);
  GaOptions options;  // 60 individuals, 12 bits per gene: the defaults
  ASSERT_EQ(options.population, 60);
  ASSERT_EQ(options.bits_per_gene, 12);
  GeneticAlgorithm ga(options);
  int successes = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const OptimizerSummary r =
        ga.Maximize([&](const Pose& p) { return fitness.F(p); }, SearchSpace::PaperDefault(), seed);
    const Pose& b = r.best_pose;
    const double dxy = std::hypot(b.x_mm - s.truth.x_mm, b.y_mm - s.truth.y_mm);
    const double dangle = std::abs(InPlaneErrorDeg(b, s.truth));
    const double ddepth = std::abs(b.z_mm - s.truth.z_mm);
    const bool ok = r.best_fitness >= 0.98 * at_truth && dxy <= 5 && dangle <= 2 && ddepth <= 15;
    successes += ok;
    std::printf("seed %2llu: F %.4f (truth %.4f) xy %.2f mm, in-plane %.2f deg, depth %.2f mm, "
                "tilt %.2f deg, %d generations, %lld evaluations %s\n",
                static_cast<unsigned long long>(seed), r.best_fitness, at_truth, dxy, dangle, ddepth,
                TiltDeg(b), r.generations, static_cast<long long>(r.evaluations), ok ? "" : "FAILED");
  }
  EXPECT_GE(successes, 9);
}

TEST(GeneticAlgorithmTest, EstimatePoseRecognisesTheRenderedPair) {
  const auto& s = testing::SharedScene();
  GeneticAlgorithm ga;
  const EstimateResult r = EstimatePose(s.model, s.rig, s.frame.left_rgb, s.frame.right_rgb,
                                        FitnessOptions{}, ga, SearchSpace::PaperDefault(), 3);
  EXPECT_LT(TranslationErrorMm(r.summary.best_pose, s.truth), 15.0);
  EXPECT_LT(std::abs(InPlaneErrorDeg(r.summary.best_pose, s.truth)), 2.0);
  EXPECT_EQ(r.best.f, r.summary.best_fitness);
}

TEST(RandomSearchTest, IsDeterministicAndHonoursTheBudget) {
  RandomSearchOptions o;
  o.evaluations = 500;
  RandomSearch search(o);
  const Objective f = [](const Pose& p) { return -std::abs(p.x_mm); };
  const OptimizerSummary a = search.Maximize(f, SearchSpace::PaperDefault(), 9);
  const OptimizerSummary b = search.Maximize(f, SearchSpace::PaperDefault(), 9);
  EXPECT_EQ(a.evaluations, 500);
  EXPECT_EQ(a.best_fitness, b.best_fitness);
}

}  // namespace
}  // namespace photomodel

namespace photomodel {
namespace {

// Genes may decode to |e| > 1 (e3 spans [-1, 1] and e1, e2 add to it): every pose an optimizer
// evaluates or returns must still be a valid pose.
TEST(GeneticAlgorithmTest, EvaluatesAndReturnsOnlyValidPoses) {
  SearchSpace space = SearchSpace::PaperDefault();
  space.lower.e1 = space.lower.e2 = space.lower.e3 = -1;
  space.upper.e1 = space.upper.e2 = space.upper.e3 = 1;
  int invalid = 0;
  GeneticAlgorithm ga;
  const OptimizerSummary s = ga.Maximize(
      [&](const Pose& p) {
        invalid += p.VectorNormSquared() > 1.0 + 1e-12;
        return p.e1 + p.e2 + p.e3;  // pulls the search to the corner |e| = sqrt(3)
      },
      space, 8);
  EXPECT_EQ(invalid, 0);
  EXPECT_NO_THROW(ValidatePose(s.best_pose, "best"));
  EXPECT_NEAR(s.best_pose.VectorNormSquared(), 1.0, 1e-9);
}

}  // namespace
}  // namespace photomodel
