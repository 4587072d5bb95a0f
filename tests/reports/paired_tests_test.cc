#include "reports/paired_tests.h"

#include <gtest/gtest.h>

#include <cmath>

namespace photomodel {
namespace {

TEST(PairedTests, ExactMcNemarByHand) {
  // 2 pairs where only A succeeded, 8 where only B did: p = 2 (1 + 10 + 45) / 2^10.
  const TestResult r = ExactMcNemarTest(2, 8);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 6);
  EXPECT_NEAR(r.p_value, 112.0 / 1024, 1e-14);
  EXPECT_NEAR(ExactMcNemarTest(8, 2).p_value, 112.0 / 1024, 1e-14);  // symmetric
  EXPECT_DOUBLE_EQ(ExactMcNemarTest(0, 0).p_value, 1);
  EXPECT_DOUBLE_EQ(ExactMcNemarTest(5, 5).p_value, 1);
  // 0 of 6 discordant the other way: 2 / 2^6.
  EXPECT_NEAR(ExactMcNemarTest(0, 6).p_value, 2.0 / 64, 1e-15);
}

TEST(PairedTests, SignTestDropsZeros) {
  const TestResult r = SignTest({1, 2, 0, 3, -1, 4, 5, 0, 6, 7, 8, -2});  // 8 up, 2 down
  EXPECT_DOUBLE_EQ(r.statistic, 6);
  EXPECT_NEAR(r.p_value, 112.0 / 1024, 1e-14);
}

// R's ?wilcox.test example (Hollander & Wolfe, depression scores): V = 40, one-sided p = 0.01953,
// so two-sided 0.03906 = 2 * 10 / 2^9 (10 subsets of {1..9} have a rank sum <= 5).
TEST(PairedTests, WilcoxonExactMatchesThePublishedExample) {
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  std::vector<double> d;
  for (size_t i = 0; i < x.size(); ++i) d.push_back(x[i] - y[i]);
  const TestResult r = WilcoxonSignedRankTest(d);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 40);
  EXPECT_NEAR(r.p_value, 20.0 / 512, 1e-14);
  for (double& v : d) v = -v;  // the other direction: W+ = 5, the same p
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankTest(d).statistic, 5);
  EXPECT_NEAR(WilcoxonSignedRankTest(d).p_value, 20.0 / 512, 1e-14);
}

TEST(PairedTests, WilcoxonNormalApproximationWithTies) {
  // |d| = 1,1,2,2,3 (ranks 1.5,1.5,3.5,3.5,5), the -3 negative: W+ = 10, mean 7.5,
  // var = 5*6*11/24 - (6 + 6)/48 = 13.5; z = (2.5 - 0.5) / sqrt(13.5).
  const TestResult r = WilcoxonSignedRankTest({1, 1, 2, 2, -3, 0});
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 10);
  EXPECT_NEAR(r.p_value, 2 * (1 - NormalCdf(2.0 / std::sqrt(13.5))), 1e-12);
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankTest({0, 0, 0}).p_value, 1);
}

TEST(PairedTests, SmallestAttainablePValue) {
  EXPECT_DOUBLE_EQ(SmallestAttainablePValue(0), 1);
  EXPECT_DOUBLE_EQ(SmallestAttainablePValue(1), 1);
  EXPECT_DOUBLE_EQ(SmallestAttainablePValue(5), 1.0 / 16);  // cannot reach 0.05
  EXPECT_DOUBLE_EQ(SmallestAttainablePValue(6), 1.0 / 32);
  // All 6 positive, no ties: the exact Wilcoxon reaches exactly this bound.
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankTest({1, 2, 3, 4, 5, 6}).p_value, 1.0 / 32);
}

}  // namespace
}  // namespace photomodel
