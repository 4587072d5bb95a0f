#include "engine/batch/trial_expansion.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "engine/error.h"
#include "engine/rng.h"
#include "tests/engine/batch/batch_test_util.h"

namespace photomodel {
namespace {

ExperimentSpec Resolved(const Json& json, const FrameSource& source) {
  ExperimentSpec s = ParseExperimentSpec(json, "spec.json");
  ResolveConditions(s, source.Keys());
  return s;
}

TEST(TrialExpansion, KeysOrderAndSeeds) {
  SyntheticFrameSource source(testing::SmallSourceOptions());
  const ExperimentSpec s = Resolved(testing::SmallSpecJson(), source);
  const auto trials = ExpandTrials(s, source.Keys());
  ASSERT_EQ(trials.size(), 2u * 1 * 2 * 3);
  EXPECT_EQ(trials[0].trial_id, "No.1/fluorescent/400lx/r0/t0");
  EXPECT_EQ(trials[1].trial_id, "No.1/fluorescent/400lx/r0/t1");
  EXPECT_EQ(trials[3].trial_id, "No.1/fluorescent/700lx/r0/t0");
  EXPECT_EQ(trials.back().trial_id, "No.2/fluorescent/700lx/r0/t2");
  std::set<std::string> ids;
  std::set<uint64_t> seeds;
  for (size_t i = 0; i < trials.size(); ++i) {
    EXPECT_EQ(trials[i].index, static_cast<int>(i));
    EXPECT_EQ(trials[i].pair_key, trials[i].trial_id);  // no sweep: the key is the id
    EXPECT_EQ(trials[i].seed, DeriveSeed(11, trials[i].pair_key));
    ids.insert(trials[i].trial_id);
    seeds.insert(trials[i].seed);
  }
  EXPECT_EQ(ids.size(), trials.size());
  EXPECT_EQ(seeds.size(), trials.size());
}

TEST(TrialExpansion, SeedsDependOnlyOnSpecSeedAndKey) {
  SyntheticFrameSource source(testing::SmallSourceOptions());
  Json narrow = testing::SmallSpecJson();
  narrow["conditions"]["cloths"] = {"No.2"};
  const auto all = ExpandTrials(Resolved(testing::SmallSpecJson(), source), source.Keys());
  const auto some = ExpandTrials(Resolved(narrow, source), source.Keys());
  for (const auto& t : some) {
    auto it = std::find_if(all.begin(), all.end(),
                           [&](const TrialSpec& a) { return a.trial_id == t.trial_id; });
    ASSERT_NE(it, all.end());
    EXPECT_EQ(it->seed, t.seed);
  }
}

TEST(TrialExpansion, SweepIsACartesianProduct) {
  SyntheticFrameSource source(testing::SmallSourceOptions());
  Json j = testing::SmallSpecJson();
  j["sweep"] = {{"population", {10, 20}}, {"mutation_rate", {0.01, 0.05, 0.1}}};
  const ExperimentSpec s = Resolved(j, source);
  const auto points = ExpandSweep(s);
  ASSERT_EQ(points.size(), 6u);
  // nlohmann objects are ordered by key: mutation_rate is the first axis.
  EXPECT_EQ(points[0].name, "mutation_rate=0.01,population=10");
  EXPECT_EQ(points[1].name, "mutation_rate=0.01,population=20");
  EXPECT_EQ(points[5].optimizer["population"], 20);
  EXPECT_EQ(points[5].optimizer["mutation_rate"], 0.1);
  EXPECT_EQ(points[5].values, (Json{{"population", 20}, {"mutation_rate", 0.1}}));
  const auto trials = ExpandTrials(s, source.Keys());
  EXPECT_EQ(trials.size(), 12u * 6);
  EXPECT_EQ(trials[0].trial_id, "No.1/fluorescent/400lx/r0/t0/mutation_rate=0.01,population=10");
}

// Common random numbers: every sweep point searches frame f, trial t from the same seed, and the
// records say so by their pair key; trials of one point still have distinct seeds.
TEST(TrialExpansion, SweepPointsShareSeedsByPairKey) {
  SyntheticFrameSource source(testing::SmallSourceOptions());
  Json j = testing::SmallSpecJson();
  j["sweep"] = {{"population", {10, 20, 30}}};
  const auto trials = ExpandTrials(Resolved(j, source), source.Keys());
  std::map<std::string, std::set<uint64_t>> seeds_by_key;
  std::map<std::string, std::set<std::string>> ids_by_key;
  for (const auto& t : trials) {
    seeds_by_key[t.pair_key].insert(t.seed);
    ids_by_key[t.pair_key].insert(t.trial_id);
    EXPECT_EQ(t.trial_id.rfind(t.pair_key + "/population=", 0), 0u) << t.trial_id;
  }
  ASSERT_EQ(seeds_by_key.size(), trials.size() / 3);
  std::set<uint64_t> distinct;
  for (const auto& [key, seeds] : seeds_by_key) {
    EXPECT_EQ(seeds.size(), 1u) << key;
    EXPECT_EQ(ids_by_key[key].size(), 3u) << key;
    distinct.insert(*seeds.begin());
  }
  EXPECT_EQ(distinct.size(), seeds_by_key.size());
  // Without the sweep the same frames and trials get the same seeds.
  const auto plain = ExpandTrials(Resolved(testing::SmallSpecJson(), source), source.Keys());
  for (const auto& t : plain) EXPECT_EQ(*seeds_by_key.at(t.pair_key).begin(), t.seed);
}

TEST(TrialExpansion, ShardsPartitionTheTrials) {
  const Shard s = ParseShard("1/3", "--shard");
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 3);
  int covered = 0;
  for (int i = 0; i < 30; ++i) {
    int owners = 0;
    for (int k = 0; k < 3; ++k) owners += Shard{k, 3}.Contains(i);
    EXPECT_EQ(owners, 1);
    covered += owners;
  }
  EXPECT_EQ(covered, 30);
  for (const char* bad : {"3/3", "-1/2", "a/2", "1", "1/0", "1/2x"})
    EXPECT_THROW(ParseShard(bad, "--shard"), InputError) << bad;
}

}  // namespace
}  // namespace photomodel
