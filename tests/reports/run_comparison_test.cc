#include "reports/run_comparison.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/error.h"
#include "tests/reports/synthetic_run.h"

namespace photomodel {
namespace {

class RunComparisonTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = testing::MakeTempDir("compare"); }
  void TearDown() override { std::filesystem::remove_all(root_); }
  RunData Make(const std::string& name, double fitness_offset, double seconds) {
    testing::SyntheticRunOptions o;
    o.fitness_offset = fitness_offset;
    o.seconds = seconds;
    o.distributions = false;
    const std::string dir = root_ + "/" + name;
    testing::WriteSyntheticRun(dir, o);
    return ReadRun(dir);
  }
  static const MetricComparison& Overall(const RunComparison& c, const std::string& metric) {
    for (const auto& m : c.overall)
      if (m.metric == metric) return m;
    throw std::logic_error("no metric " + metric);
  }
  std::string root_;
};

// The same results, only slower (another --jobs on a loaded machine): nothing deterministic
// differs, and time is listed, not gated.
TEST_F(RunComparisonTest, IdenticalResultsSlowerDoNotRegress) {
  const RunData a = Make("a", 0, 0.5), b = Make("b", 0, 1.0);
  const RunComparison c = CompareRuns(a, b, {});
  EXPECT_FALSE(c.regression);
  EXPECT_TRUE(c.comparability.comparable);
  EXPECT_EQ(c.comparability.shared_trials, 36u);
  for (const char* metric : {"success rate", "fitness", "evaluations"}) {
    EXPECT_EQ(Overall(c, metric).verdict, "identical") << metric;
    EXPECT_EQ(Overall(c, metric).pairs, 36u);
  }
  EXPECT_EQ(Overall(c, "CPU s / evaluation").verdict, "listed, not gated");
  EXPECT_NEAR(Overall(c, "CPU s / evaluation").effect.estimate, 1.0, 1e-12);  // +100 %
  ASSERT_EQ(c.cells.size(), 12u * 3);
  for (const auto& m : c.cells) EXPECT_EQ(m.verdict, "identical") << m.scope;
  const std::string md = ComparisonMarkdown(c);
  EXPECT_NE(md.find("no regression"), std::string::npos);
  EXPECT_LT(md.find("shared trial ids"), md.find("### Overall"));  // comparability first
}

TEST_F(RunComparisonTest, LowerFitnessRegressesAndTimeOnlyWhenGated) {
  const RunData a = Make("a", 0, 0.5), b = Make("b", -0.3, 1.0);
  const RunComparison c = CompareRuns(a, b, {});
  EXPECT_TRUE(c.regression);
  const MetricComparison& fitness = Overall(c, "fitness");
  EXPECT_EQ(fitness.test, "Wilcoxon signed-rank");
  EXPECT_EQ(fitness.informative, 36u);
  EXPECT_TRUE(fitness.regression);
  EXPECT_NEAR(fitness.effect.estimate, -0.3, 1e-9);
  EXPECT_NEAR(fitness.effect.low, -0.3, 1e-9);  // every pair drops by 0.3
  EXPECT_LT(fitness.adjusted_p, 1e-6);
  EXPECT_FALSE(Overall(c, "CPU s / evaluation").regression);
  // Cells of 3 pairs each cannot decide after Holm over 36 tests.
  for (const auto& m : c.cells)
    if (m.metric == "fitness") {
      EXPECT_EQ(m.verdict, "too few samples to decide") << m.scope;
    }
  EXPECT_NE(ComparisonMarkdown(c).find("REGRESSION"), std::string::npos);

  ComparisonOptions timed;
  timed.gate_time = true;
  const RunComparison t = CompareRuns(a, Make("slower", 0, 1.0), timed);
  EXPECT_TRUE(Overall(t, "CPU s / evaluation").regression);  // twice the CPU per evaluation
  EXPECT_TRUE(t.regression);
  timed.tolerances.Parse("time=1.5", "--tolerance");  // within a 150 % noise margin
  EXPECT_FALSE(CompareRuns(a, Make("slower2", 0, 1.0), timed).regression);

  // A generous tolerance accepts the same change.
  ComparisonOptions loose;
  loose.tolerances.Parse("fitness=0.5", "--tolerance");
  const RunComparison l = CompareRuns(a, b, loose);
  EXPECT_FALSE(l.regression);
  EXPECT_EQ(Overall(l, "fitness").verdict, "worse (within tolerance)");
}

TEST_F(RunComparisonTest, OtherFramesOrNoSharedIdsAreNotComparable) {
  const RunData a = Make("a", 0, 0.5);
  RunData other = Make("b", 0, 0.5);
  other.manifest["dataset_hash"] = "0123456789abcdef";
  RunData base = a;
  base.manifest["dataset_hash"] = "fedcba9876543210";
  const RunComparison c = CompareRuns(base, other, {});
  EXPECT_FALSE(c.comparability.comparable);
  ASSERT_EQ(c.comparability.problems.size(), 1u);
  EXPECT_NE(ComparisonMarkdown(c).find("NOT COMPARABLE"), std::string::npos);

  RunData renamed = Make("c", -0.3, 0.5);
  for (auto& t : renamed.trials) t.pair_key += "/elsewhere";
  ComparisonOptions allow;
  allow.allow_different = true;
  const RunComparison u = CompareRuns(a, renamed, allow);
  EXPECT_EQ(u.comparability.shared_trials, 0u);
  EXPECT_FALSE(u.comparability.comparable);
  EXPECT_EQ(Overall(u, "fitness").test, "Mann-Whitney U (unpaired)");
  EXPECT_FALSE(Overall(u, "fitness").paired);
  EXPECT_TRUE(u.cells.empty());
  const std::string md = ComparisonMarkdown(u);
  EXPECT_NE(md.find("**Warning:**"), std::string::npos);
  EXPECT_LT(md.find("**Warning:**"), md.find("### Overall"));
}

// Another build, host or job count is what a gate compares: listed, never blocking.
TEST_F(RunComparisonTest, OtherBuildHostAndJobsAreOnlyListed) {
  RunData a = Make("a", 0, 0.5), b = Make("b", 0, 0.5);
  b.manifest["git_commit"] = "123456";
  b.manifest["host"] = "ci-runner";
  b.manifest["sessions"] = Json::array({Json{{"jobs", 2}}});
  const RunComparison c = CompareRuns(a, b, {});
  EXPECT_TRUE(c.comparability.comparable);
  size_t differing = 0;
  for (const auto& row : c.comparability.rows) {
    differing += !row.same;
    EXPECT_FALSE(row.blocking) << row.item;
  }
  EXPECT_EQ(differing, 3u);
}

TEST(ComparisonTolerancesTest, ParseErrorsNameTheOption) {
  ComparisonTolerances t;
  EXPECT_THROW(t.Parse("speed=1", "--tolerance"), InputError);
  EXPECT_THROW(t.Parse("fitness", "--tolerance"), InputError);
  EXPECT_THROW(t.Parse("alpha=2", "--tolerance"), InputError);
  EXPECT_THROW(t.Parse("evaluations=-1", "--tolerance"), InputError);
  t.Parse("success=0.1,alpha=0.01,evaluations=0.2", "--tolerance");
  EXPECT_DOUBLE_EQ(t.success_rate, 0.1);
  EXPECT_DOUBLE_EQ(t.alpha, 0.01);
  EXPECT_DOUBLE_EQ(t.evaluations, 0.2);
}

}  // namespace
}  // namespace photomodel
