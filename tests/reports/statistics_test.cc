#include "reports/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace photomodel {
namespace {

TEST(StatisticsTest, Descriptive) {
  const std::vector<double> v = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(Mean(v), 2.5);
  EXPECT_NEAR(SampleSd(v), std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(Median(v), 2.5);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.0), 1);
  EXPECT_DOUBLE_EQ(Quantile(v, 1.0), 4);
  EXPECT_TRUE(std::isnan(Mean({})));
  EXPECT_TRUE(std::isnan(SampleSd({1.0})));
}

TEST(StatisticsTest, StudentTMatchesTables) {
  EXPECT_NEAR(StudentTCdf(2.228, 10), 0.975, 1e-3);
  EXPECT_NEAR(StudentTCdf(-2.228, 10), 0.025, 1e-3);
  EXPECT_NEAR(StudentTCdf(12.706, 1), 0.975, 1e-3);
  EXPECT_NEAR(StudentTCdf(1.96, 1e6), NormalCdf(1.96), 1e-4);
  EXPECT_NEAR(StudentTCdf(0, 3), 0.5, 1e-12);
  // t table, two-sided 0.01 at 5 df: 4.032.
  EXPECT_NEAR(StudentTCdf(4.032, 5), 0.995, 1e-4);
}

TEST(StatisticsTest, BinomialCdf) {
  // P(X <= 2), X ~ Bin(10, 1/2) = (1 + 10 + 45) / 1024.
  EXPECT_NEAR(BinomialCdf(2, 10, 0.5), 56.0 / 1024, 1e-15);
  EXPECT_NEAR(BinomialCdf(0, 3, 0.2), 0.512, 1e-15);
  EXPECT_DOUBLE_EQ(BinomialCdf(5, 5, 0.3), 1.0);
}

TEST(StatisticsTest, WelchTTest) {
  // a: mean 3, var 2.5; b: mean 6, var 10 -> t = 3 / sqrt(0.5 + 2) = 1.8974, df = 5.882.
  const TestResult r = WelchTTest({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10});
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.statistic, 1.897367, 1e-5);
  EXPECT_NEAR(r.df, 5.882353, 1e-5);
  EXPECT_NEAR(r.p_value, 0.1075, 2e-3);
  EXPECT_FALSE(WelchTTest({1}, {2, 3}).valid);
  EXPECT_DOUBLE_EQ(WelchTTest({1, 1}, {1, 1}).p_value, 1);
}

TEST(StatisticsTest, TwoProportionAndMannWhitney) {
  const TestResult z = TwoProportionZTest(50, 100, 70, 100);
  EXPECT_NEAR(z.statistic, 2.8868, 1e-3);
  EXPECT_NEAR(z.p_value, 0.00389, 1e-4);
  EXPECT_DOUBLE_EQ(TwoProportionZTest(10, 10, 10, 10).p_value, 1);
  const TestResult u = MannWhitneyTest({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_GT(u.statistic, 0);
  EXPECT_LT(u.p_value, 0.02);
  EXPECT_DOUBLE_EQ(MannWhitneyTest({1, 1, 1}, {1, 1}).p_value, 1);
}

TEST(StatisticsTest, Spearman) {
  EXPECT_NEAR(SpearmanRho({1, 2, 3, 4}, {10, 20, 30, 40}), 1, 1e-12);
  EXPECT_NEAR(SpearmanRho({1, 2, 3, 4}, {4, 3, 2, 1}), -1, 1e-12);
  EXPECT_TRUE(std::isnan(SpearmanRho({1, 2}, {3, 3})));
}

}  // namespace
}  // namespace photomodel
