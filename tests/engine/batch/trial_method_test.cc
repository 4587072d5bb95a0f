// The feature peer as a trial method: validated like an optimizer, run by the batch runner
// beside the GA, recorded in the same trial records.
#include "engine/batch/trial_method.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "engine/batch/batch_runner.h"
#include "engine/error.h"
#include "tests/engine/batch/batch_test_util.h"

namespace photomodel {
namespace {

std::string SpecError(const Json& j) {
  try {
    ParseExperimentSpec(j, "peer.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Json PeerSpec() {
  Json j = testing::SmallSpecJson();
  j["conditions"]["cloths"] = {"No.3"};
  j["conditions"]["lux"] = {700};
  j["trials"] = 1;
  j["optimizer"] = {{"kind", "ga"}};  // a swept kind takes the settings as written: none foreign to "features"
  j["sweep"] = {{"kind", {"ga", "features"}}};
  j.erase("distributions");
  return j;
}

TEST(TrialMethod, FeaturesIsAKindWithValidatedSettings) {
  const Json resolved = ResolveTrialMethod(JsonReader(Json{{"kind", "features"}}, "x.json", "optimizer"));
  EXPECT_TRUE(IsFeatureMethod(resolved));
  EXPECT_EQ(resolved["features"], "orb");
  EXPECT_EQ(resolved["min_inliers"], 12);
  EXPECT_FALSE(IsFeatureMethod(ResolveTrialMethod(JsonReader(Json{{"kind", "cmaes"}}, "x.json", "optimizer"))));

  Json bad = PeerSpec();
  bad.erase("sweep");
  bad["optimizer"] = {{"kind", "features"}, {"features", "sift"}};
  const std::string message = SpecError(bad);
  EXPECT_NE(message.find("optimizer.features"), std::string::npos) << message;
  EXPECT_NE(message.find("orb or akaze"), std::string::npos) << message;
  bad["optimizer"] = {{"kind", "featurs"}};
  EXPECT_NE(SpecError(bad).find("did you mean \"features\""), std::string::npos) << SpecError(bad);
}

// The GA and the feature peer on the same rendered frame, in one run.
TEST(TrialMethod, TheRunnerRunsThePeerBesideTheGa) {
  const std::string dir = testing::TempDir("peer");
  SyntheticSourceOptions source_options = testing::SmallSourceOptions();
  source_options.image_scale = 1.0;  // features need the full-size texture
  SyntheticFrameSource source(source_options);
  RunOptions o;
  o.out_dir = dir;
  o.jobs = 2;
  o.log = nullptr;
  RunExperiment(ParseExperimentSpec(PeerSpec(), "peer.json"), source, o);
  const auto records = testing::Records(dir);
  ASSERT_EQ(records.size(), 2u);
  const Json& peer = records[1];
  EXPECT_EQ(peer["optimizer"], "features");
  EXPECT_EQ(peer["setting"], "kind=features");
  EXPECT_EQ(peer["evaluations"], 0);
  EXPECT_EQ(peer["termination"], "direct") << peer.dump();
  // The bounds of feature_pose_test: sharp in the plane, loose in depth (homography decomposition).
  const Json& truth = peer["ground_truth"];
  const Json& pose = peer["best_pose"];
  EXPECT_LT(std::hypot(pose["x_mm"].get<double>() - truth["x_mm"].get<double>(),
                       pose["y_mm"].get<double>() - truth["y_mm"].get<double>()), 5.0) << peer.dump();
  EXPECT_LT(std::abs(peer["depth_error_mm"].get<double>()), 30.0) << peer.dump();
  EXPECT_LT(std::abs(peer["in_plane_error_deg"].get<double>()), 2.0) << peer.dump();
  EXPECT_TRUE(peer["recognized"].get<bool>()) << peer.dump();
  std::filesystem::remove_all(dir);
}

// Without enough matches the peer has no pose: recorded, but neither recognised nor correct.
TEST(TrialMethod, NoPoseIsAFailureNotAGuess) {
  const std::string dir = testing::TempDir("peer_none");
  SyntheticFrameSource source(testing::SmallSourceOptions());
  Json j = PeerSpec();
  j.erase("sweep");
  j["optimizer"] = {{"kind", "features"}, {"min_inliers", 100000}};
  RunOptions o;
  o.out_dir = dir;
  o.log = nullptr;
  RunExperiment(ParseExperimentSpec(j, "peer.json"), source, o);
  const auto records = testing::Records(dir);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["termination"], "no_estimate");
  EXPECT_FALSE(records[0]["recognized"].get<bool>());
  EXPECT_FALSE(records[0]["correct"].get<bool>());
  std::filesystem::remove_all(dir);
}

TEST(TrialMethod, RefineTakesGaSettingsOnly) {
  const Json resolved = ResolveTrialMethod(JsonReader(
      Json{{"kind", "features"}, {"refine", {{"population", 20}}}}, "x.json", "optimizer"));
  ASSERT_TRUE(resolved.contains("refine"));
  EXPECT_EQ(resolved["refine"]["kind"], "ga");
  EXPECT_EQ(resolved["refine"]["population"], 20);
  EXPECT_EQ(resolved["refine"]["mutation_rate"], 0.05);  // the GA's defaults filled in
  EXPECT_FALSE(ResolveTrialMethod(JsonReader(Json{{"kind", "features"}}, "x.json", "optimizer")).contains("refine"));

  Json bad = PeerSpec();
  bad.erase("sweep");
  bad["optimizer"] = {{"kind", "features"}, {"refine", {{"kind", "cmaes"}}}};
  EXPECT_NE(SpecError(bad).find("optimizer.refine.kind: only the GA"), std::string::npos) << SpecError(bad);
  bad["optimizer"] = {{"kind", "features"}, {"refine", {{"populaton", 20}}}};
  EXPECT_NE(SpecError(bad).find("did you mean \"population\""), std::string::npos) << SpecError(bad);
}

// The hybrid: the peer's pose seeds the GA, which keeps it unless the fitness finds better, and
// without a peer pose the GA still gives one.
TEST(TrialMethod, RefineStartsTheGaFromThePeersPoseOrWithoutIt) {
  const std::string dir = testing::TempDir("peer_refine");
  SyntheticSourceOptions source_options = testing::SmallSourceOptions();
  source_options.image_scale = 1.0;
  SyntheticFrameSource source(source_options);
  Json j = PeerSpec();
  j.erase("sweep");
  j.erase("optimizer");
  j["optimizers"] = {{"peer", {{"kind", "features"}}},
                     {"hybrid", {{"kind", "features"}, {"refine", {{"max_generations", 30}}}}},
                     {"hybrid_blind", {{"kind", "features"}, {"min_inliers", 100000},
                                       {"refine", {{"max_generations", 30}}}}}};
  RunOptions o;
  o.out_dir = dir;
  o.jobs = 2;
  o.log = nullptr;
  RunExperiment(ParseExperimentSpec(j, "peer.json"), source, o);
  std::map<std::string, Json> by_setting;
  for (const auto& r : testing::Records(dir)) by_setting[r["setting"].get<std::string>()] = r;
  ASSERT_EQ(by_setting.size(), 3u);
  const Json& peer = by_setting.at("optimizer=peer");
  const Json& hybrid = by_setting.at("optimizer=hybrid");
  const Json& blind = by_setting.at("optimizer=hybrid_blind");
  EXPECT_EQ(peer["termination"], "direct");
  EXPECT_GT(hybrid["evaluations"].get<int>(), 0);
  EXPECT_GE(hybrid["fitness"].get<double>(), peer["fitness"].get<double>()) << hybrid.dump();
  EXPECT_TRUE(hybrid["correct"].get<bool>()) << hybrid.dump();
  EXPECT_NE(blind["termination"], "no_estimate");
  EXPECT_GT(blind["evaluations"].get<int>(), 0);
  EXPECT_TRUE(blind["recognized"].get<bool>()) << blind.dump();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace photomodel
