#include "reports/bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "reports/multiple_testing.h"
#include "reports/statistics.h"

namespace photomodel {
namespace {

TEST(Bootstrap, SeededAndCoversTheMean) {
  std::vector<double> v;
  for (int i = 0; i < 200; ++i) v.push_back(std::sin(i * 1.3) + 0.001 * i);  // mean ~ 0.1
  const Interval a = MeanInterval(v, 42), b = MeanInterval(v, 42), c = MeanInterval(v, 43);
  EXPECT_DOUBLE_EQ(a.estimate, Mean(v));
  EXPECT_EQ(a.low, b.low);  // the same seed, the same interval
  EXPECT_EQ(a.high, b.high);
  EXPECT_NE(a.low, c.low);
  EXPECT_LT(a.low, a.estimate);
  EXPECT_GT(a.high, a.estimate);
  // The percentile interval is close to mean +- 1.96 sd / sqrt(n) for a sample this size.
  const double half = 1.96 * SampleSd(v) / std::sqrt(200.0);
  EXPECT_NEAR(a.high - a.low, 2 * half, 0.15 * 2 * half);
}

TEST(Bootstrap, DegenerateAndEmpty) {
  const Interval same = MeanInterval({0.5, 0.5, 0.5}, 1);
  EXPECT_DOUBLE_EQ(same.low, 0.5);
  EXPECT_DOUBLE_EQ(same.high, 0.5);
  EXPECT_TRUE(std::isnan(MeanInterval({}, 1).estimate));
  EXPECT_EQ(FormatInterval(MeanInterval({}, 1)), "-");
  EXPECT_EQ(FormatInterval(Interval{0.5, 0.25, 0.75}, 2), "0.50 [0.25, 0.75]");
}

// aRT without a success is infinite: kept as such in the order statistics.
TEST(Bootstrap, InfiniteStatisticsAreKept) {
  const std::vector<double> success = {0, 0, 0, 1};
  const Interval art = BootstrapInterval(
      success.size(),
      [&](const std::vector<size_t>& index) {
        double k = 0;
        for (size_t i : index) k += success[i];
        return k > 0 ? 100.0 * static_cast<double>(index.size()) / k
                     : std::numeric_limits<double>::infinity();
      },
      5);
  EXPECT_DOUBLE_EQ(art.estimate, 400);
  EXPECT_TRUE(std::isinf(art.high));  // 0.75^4 = 32 % of the draws have no success
  EXPECT_LE(art.low, 200);
}

TEST(Bootstrap, ClusterIntervalReflectsTheClusters) {
  // Two clusters far apart with no spread inside: resampling trials would give a narrow interval,
  // resampling clusters gives [0, 1].
  const std::vector<std::vector<double>> clusters = {{0, 0, 0, 0}, {1, 1, 1, 1}};
  const Interval i = ClusterMeanInterval(clusters, 3);
  EXPECT_DOUBLE_EQ(i.estimate, 0.5);
  EXPECT_DOUBLE_EQ(i.low, 0);
  EXPECT_DOUBLE_EQ(i.high, 1);
}

// Two frames that differ, trials (seeds) within them that do not: the two-level bootstrap draws
// frames first, so its interval is the frames' range; resampling the pooled trials, as if each
// were its own replicate, gives a narrower one.
TEST(Bootstrap, TwoLevelIntervalResamplesFramesThenTrials) {
  const std::vector<std::vector<double>> frames = {{1, 1, 1, 1}, {3, 3, 3, 3}};
  const Interval two = TwoLevelMeanInterval(frames, 11);
  EXPECT_DOUBLE_EQ(two.estimate, 2);
  // Draws are 1, 2 or 3 with probabilities 1/4, 1/2, 1/4: the 2.5 % and 97.5 % points are 1, 3.
  EXPECT_DOUBLE_EQ(two.low, 1);
  EXPECT_DOUBLE_EQ(two.high, 3);
  const Interval pooled = MeanInterval({1, 1, 1, 1, 3, 3, 3, 3}, 11);
  EXPECT_GT(pooled.low, 1);
  EXPECT_LT(pooled.high, 3);
  // Frames alike, trials within them spread: the interval comes from the trials alone.
  const Interval alike = TwoLevelMeanInterval({{1, 3}, {1, 3}, {1, 3}}, 11);
  EXPECT_DOUBLE_EQ(alike.estimate, 2);
  EXPECT_LT(alike.low, 2);
  EXPECT_GT(alike.high, 2);
  // No spread at all: no width; an empty frame: no interval.
  const Interval flat = TwoLevelMeanInterval({{2, 2}, {2, 2}}, 11);
  EXPECT_DOUBLE_EQ(flat.low, 2);
  EXPECT_DOUBLE_EQ(flat.high, 2);
  EXPECT_TRUE(std::isnan(TwoLevelMeanInterval({{1}, {}}, 11).estimate));
}

// Several groups redrawn together, each on two levels, into one statistic; seeded.
TEST(Bootstrap, TwoLevelIntervalOfAStatisticOfGroups) {
  const FrameGroups groups = {{{0.9, 0.91}, {0.5, 0.52}}, {{0.8, 0.8}, {0.3, 0.31}}};
  const auto difference = [](const std::vector<double>& m) { return m[0] - m[1]; };
  const Interval a = TwoLevelInterval(groups, difference, 5);
  const Interval b = TwoLevelInterval(groups, difference, 5);
  EXPECT_NEAR(a.estimate, (0.905 + 0.51) / 2 - (0.8 + 0.305) / 2, 1e-12);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  // The frames differ by ~0.4 within each group: the difference can swing by that much.
  EXPECT_LT(a.low, 0);
  EXPECT_GT(a.high, 0.4);
}

// Holm (1979) by hand: p = (0.01, 0.04, 0.03, 0.005) -> sorted 0.005*4, 0.01*3, 0.03*2, 0.04*1
// = 0.02, 0.03, 0.06, 0.06 (monotone).
TEST(MultipleTesting, HolmByHand) {
  const std::vector<double> adjusted = HolmAdjust({0.01, 0.04, 0.03, 0.005, NAN});
  ASSERT_EQ(adjusted.size(), 5u);
  EXPECT_NEAR(adjusted[0], 0.03, 1e-15);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[3], 0.02, 1e-15);
  EXPECT_TRUE(std::isnan(adjusted[4]));
  EXPECT_DOUBLE_EQ(HolmAdjust({0.6, 0.7})[1], 1.0);  // capped at 1
}

}  // namespace
}  // namespace photomodel
