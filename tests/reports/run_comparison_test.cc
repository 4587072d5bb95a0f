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
  std::string root_;
};

TEST_F(RunComparisonTest, IdenticalRunsDoNotRegress) {
  const RunData a = Make("a", 0, 0.5), b = Make("b", 0, 0.5);
  const RunComparison c = CompareRuns(a, b, {});
  EXPECT_FALSE(c.regression);
  ASSERT_EQ(c.metrics.size(), 3u);
  for (const auto& m : c.metrics) EXPECT_EQ(m.verdict, "no significant change") << m.metric;
  EXPECT_NE(ComparisonMarkdown(c).find("no regression"), std::string::npos);
}

TEST_F(RunComparisonTest, LowerFitnessAndSlowerTrialsRegress) {
  const RunData a = Make("a", 0, 0.5), b = Make("b", -0.3, 1.0);
  const RunComparison c = CompareRuns(a, b, {});
  EXPECT_TRUE(c.regression);
  EXPECT_EQ(c.metrics[1].metric, "fitness");
  EXPECT_TRUE(c.metrics[1].regression);
  EXPECT_LT(c.metrics[1].result.p_value, 0.05);
  EXPECT_TRUE(c.metrics[2].regression);  // time doubled
  EXPECT_NE(ComparisonMarkdown(c).find("REGRESSION"), std::string::npos);
  // A generous tolerance accepts the same change.
  ComparisonTolerances loose;
  loose.Parse("fitness=0.5,time=2", "--tolerance");
  EXPECT_FALSE(CompareRuns(a, b, loose).regression);
}

TEST(ComparisonTolerancesTest, ParseErrorsNameTheOption) {
  ComparisonTolerances t;
  EXPECT_THROW(t.Parse("speed=1", "--tolerance"), InputError);
  EXPECT_THROW(t.Parse("fitness", "--tolerance"), InputError);
  EXPECT_THROW(t.Parse("alpha=2", "--tolerance"), InputError);
  t.Parse("success=0.1,alpha=0.01", "--tolerance");
  EXPECT_DOUBLE_EQ(t.success_rate, 0.1);
  EXPECT_DOUBLE_EQ(t.alpha, 0.01);
}

}  // namespace
}  // namespace photomodel
