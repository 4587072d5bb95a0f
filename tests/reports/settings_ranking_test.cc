#include "reports/settings_ranking.h"

#include <gtest/gtest.h>

#include <cmath>

namespace photomodel {
namespace {

TrialRecord Trial(const std::string& setting, int key, bool correct, int64_t evaluations) {
  TrialRecord t;
  t.setting = setting;
  t.pair_key = "No.1/led/100lx/r0/t" + std::to_string(key);
  t.trial_id = t.pair_key + "/" + setting;
  t.trial = key;
  t.correct = correct;
  t.evaluations = evaluations;
  return t;
}

// Two equally good settings whose successes fall on other trials (as with other seeds), one
// clearly worse, one that spends no evaluations: the groups do not depend on which trials
// succeeded, while the order inside the tied group may.
std::vector<TrialRecord> Benchmark(int shift) {
  std::vector<TrialRecord> trials;
  for (int k = 0; k < 200; ++k) {
    trials.push_back(Trial("a", k, (k + shift) % 5 != 0, 1000));
    trials.push_back(Trial("b", k, (k + shift) % 5 != 1, 1000));
    trials.push_back(Trial("c", k, (k + shift) % 2 == 0, 2000));
    trials.push_back(Trial("peer", k, k % 3 != 0, 0));
  }
  return trials;
}

TEST(SettingsRanking, TiedGroupsAreStableAcrossSeeds) {
  for (int shift : {0, 2, 3}) {
    const SettingsRanking r = RankSettings(Benchmark(shift));
    ASSERT_EQ(r.rows.size(), 4u);
    EXPECT_EQ(r.success_definition, "correct pose");
    EXPECT_EQ(r.paired_keys, 200u);
    EXPECT_EQ(r.groups, 2);
    std::map<std::string, const RankedSetting*> by_name;
    for (const auto& row : r.rows) by_name[row.setting] = &row;
    EXPECT_EQ(by_name["a"]->group, 1) << shift;
    EXPECT_EQ(by_name["b"]->group, 1) << shift;
    EXPECT_EQ(by_name["c"]->group, 2) << shift;
    EXPECT_EQ(by_name["c"]->rank, 3);
    EXPECT_EQ(by_name["peer"]->rank, 0);  // no evaluations: unranked, listed last
    EXPECT_EQ(r.rows.back().setting, "peer");
    EXPECT_DOUBLE_EQ(by_name["a"]->art.estimate, 1250);  // 200 000 evaluations / 160
    EXPECT_DOUBLE_EQ(by_name["c"]->art.estimate, 4000);
    EXPECT_LT(by_name["a"]->art.low, 1250);
    EXPECT_GT(by_name["a"]->art.high, 1250);
    EXPECT_NEAR(by_name["c"]->success.estimate, 0.5, 1e-12);
  }
}

TEST(SettingsRanking, FewTrialsAreOneGroup) {
  std::vector<TrialRecord> trials;
  for (int k = 0; k < 4; ++k) {
    trials.push_back(Trial("a", k, k != 0, 1000));
    trials.push_back(Trial("b", k, k < 2, 1000));
  }
  const SettingsRanking r = RankSettings(trials);
  EXPECT_EQ(r.groups, 1);  // 4 trials cannot separate aRT 1333 from 2000
}

}  // namespace
}  // namespace photomodel
