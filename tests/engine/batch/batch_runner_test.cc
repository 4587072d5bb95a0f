#include "engine/batch/batch_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/batch/run_merge.h"
#include "engine/error.h"
#include "engine/photo_model.h"
#include "engine/stereo_rig.h"
#include "tests/engine/batch/batch_test_util.h"

namespace photomodel {
namespace {

namespace fs = std::filesystem;

RunSummary RunSmall(const std::string& dir, int jobs, Shard shard = {}, bool resume = false,
                    const Json& spec_json = testing::SmallSpecJson()) {
  SyntheticFrameSource source(testing::SmallSourceOptions());
  RunOptions o;
  o.out_dir = dir;
  o.jobs = jobs;
  o.shard = shard;
  o.resume = resume;
  o.log = nullptr;
  return RunExperiment(ParseExperimentSpec(spec_json, "small.json"), source, o);
}

class BatchRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = testing::TempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Dir(const std::string& name) const { return root_ + "/" + name; }
  std::string root_;
};

TEST_F(BatchRunner, WritesTheDocumentedRunDirectory) {
  const RunSummary s = RunSmall(Dir("a"), 2);
  EXPECT_EQ(s.total, 12u);
  EXPECT_EQ(s.ran, 12u);
  EXPECT_EQ(s.distributions, 1u);
  for (const char* f : {"spec.resolved.json", "manifest.json", "trials.jsonl", "status.json",
                        "distributions/No.2_fluorescent_700lx_xy.json",
                        "distributions/No.2_fluorescent_700lx_angle_z.json",
                        "distributions/No.2_fluorescent_700lx_angle_x.json", "models/No.1.json",
                        "models/No.2.json", "rig.json"})
    EXPECT_TRUE(fs::exists(Dir("a") + "/" + f)) << f;
  const Json status = ReadJsonFile(Dir("a") + "/status.json");
  EXPECT_EQ(status["state"], "done");
  EXPECT_EQ(status["total"], 12);
  EXPECT_EQ(status["done"], 12);
  const Json manifest = ReadJsonFile(Dir("a") + "/manifest.json");
  for (const char* k : {"version", "git_commit", "compiler", "build_type", "libraries", "host",
                        "cpu", "start_time", "end_time", "spec_hash", "dataset_hash"})
    EXPECT_TRUE(manifest.contains(k)) << k;
  EXPECT_EQ(manifest["spec_hash"], SpecHash([] {
              ExperimentSpec s = ParseExperimentSpec(testing::SmallSpecJson(), "small.json");
              ResolveConditions(s, SyntheticFrameSource(testing::SmallSourceOptions()).Keys());
              return s;
            }()));
  // The resolved spec has the lists filled in and parses back.
  const Json resolved = ReadJsonFile(Dir("a") + "/spec.resolved.json");
  EXPECT_EQ(resolved["conditions"]["cloths"], (Json{"No.1", "No.2"}));
  EXPECT_NO_THROW(ParseExperimentSpec(resolved, "spec.resolved.json"));

  // Records: documented fields in the documented order, one per line, in expansion order.
  const std::string text = testing::ReadText(Dir("a") + "/trials.jsonl");
  const std::string first_line = text.substr(0, text.find('\n'));
  const std::vector<std::string> order = {"trial_id",
                                          "pair_key",
                                          "cloth",
                                          "light_source",
                                          "lux",
                                          "repeat",
                                          "trial",
                                          "setting",
                                          "setting_values",
                                          "seed",
                                          "optimizer",
                                          "best_pose",
                                          "fitness",
                                          "f_left",
                                          "f_right",
                                          "recognized",
                                          "ground_truth",
                                          "translation_error_mm",
                                          "rotation_error_deg",
                                          "in_plane_error_deg",
                                          "depth_error_mm",
                                          "tilt_error_deg",
                                          "correct",
                                          "generations",
                                          "evaluations",
                                          "termination",
                                          "wall_seconds",
                                          "cpu_seconds",
                                          "history",
                                          "model"};
  size_t at = 0;
  for (const auto& key : order) {
    const size_t found = first_line.find("\"" + key + "\":", at);
    ASSERT_NE(found, std::string::npos) << key;
    at = found;
  }
  const auto records = testing::Records(Dir("a"));
  ASSERT_EQ(records.size(), 12u);
  EXPECT_EQ(records[0]["trial_id"], "No.1/fluorescent/400lx/r0/t0");
  EXPECT_EQ(records[0]["setting"], "default");
  EXPECT_EQ(records[0]["generations"], 15);
  EXPECT_EQ(records[0]["history"].size(), 16u);
  EXPECT_TRUE(records[0]["ground_truth"].is_object());
  EXPECT_TRUE(records[0]["correct"].is_boolean());
  EXPECT_EQ(records[0]["model"]["reference_lux"], 700.0);
  // The model the trials searched with is the one in models/ (reports compute ADD etc. on it).
  EXPECT_EQ(records[0]["model"]["inner_count"],
            LoadModel(Dir("a") + "/models/No.1.json").inner_count());
  EXPECT_NO_THROW(LoadRig(Dir("a") + "/rig.json"));
  EXPECT_EQ(records[0]["recognized"], records[0]["fitness"].get<double>() >= 0.3);
  const Json xy = ReadJsonFile(Dir("a") + "/distributions/No.2_fluorescent_700lx_xy.json");
  EXPECT_EQ(xy["base"], "ground_truth");
  EXPECT_EQ(xy["x_mm"].size(), 5u);
}

TEST_F(BatchRunner, SameResultsForOneAndTwoJobs) {
  RunSmall(Dir("j1"), 1);
  RunSmall(Dir("j2"), 2);
  EXPECT_EQ(testing::Records(Dir("j1")), testing::Records(Dir("j2")));
  EXPECT_EQ(testing::ReadText(Dir("j1") + "/distributions/No.2_fluorescent_700lx_angle_z.json"),
            testing::ReadText(Dir("j2") + "/distributions/No.2_fluorescent_700lx_angle_z.json"));
}

TEST_F(BatchRunner, ShardsMergeIntoTheUnshardedRun) {
  RunSmall(Dir("full"), 2);
  std::vector<std::string> shards;
  for (int k = 0; k < 3; ++k) {
    shards.push_back(Dir("shard" + std::to_string(k)));
    const RunSummary s = RunSmall(shards.back(), 1, Shard{k, 3});
    EXPECT_EQ(s.total, 4u);
  }
  EXPECT_THROW(MergeRuns(Dir("partial"), {shards[0], shards[2]}), InputError);
  const MergeSummary m = MergeRuns(Dir("merged"), {shards[2], shards[0], shards[1]});
  EXPECT_EQ(m.trials, 12u);
  EXPECT_EQ(m.distributions, 3u);
  EXPECT_EQ(testing::Records(Dir("merged")), testing::Records(Dir("full")));
  EXPECT_EQ(ReadJsonFile(Dir("merged") + "/status.json")["state"], "done");
  EXPECT_EQ(ReadJsonFile(Dir("merged") + "/manifest.json")["spec_hash"],
            ReadJsonFile(Dir("full") + "/manifest.json")["spec_hash"]);
  for (const auto& e : fs::directory_iterator(Dir("full") + "/distributions"))
    EXPECT_EQ(testing::ReadText(e.path().string()),
              testing::ReadText(Dir("merged") + "/distributions/" + e.path().filename().string()));
  for (const char* f : {"models/No.1.json", "models/No.2.json", "rig.json"})
    EXPECT_EQ(testing::ReadText(Dir("merged") + "/" + f), testing::ReadText(Dir("full") + "/" + f))
        << f;
  // A merge never overwrites.
  EXPECT_THROW(MergeRuns(Dir("merged"), shards), InputError);
}

TEST_F(BatchRunner, ResumeAfterATornWriteEqualsAnUninterruptedRun) {
  RunSmall(Dir("full"), 2);
  RunSmall(Dir("cut"), 2);
  // Simulate a crash: keep 5 records and half of the 6th, status still "running", a distribution
  // lost.
  const std::string path = Dir("cut") + "/trials.jsonl";
  const auto log = ReadTrialLog(path);
  std::string text;
  for (int i = 0; i < 5; ++i) text += log.lines[i] + "\n";
  text += log.lines[5].substr(0, log.lines[5].size() / 2);
  { std::ofstream(path, std::ios::binary | std::ios::trunc) << text; }
  WriteStatus(Dir("cut") + "/status.json", "running", 12, 5);
  fs::remove(Dir("cut") + "/distributions/No.2_fluorescent_700lx_xy.json");

  // Without --resume the directory is refused.
  EXPECT_THROW(RunSmall(Dir("cut"), 2), InputError);
  const RunSummary s = RunSmall(Dir("cut"), 1, {}, true);
  EXPECT_EQ(s.skipped, 5u);
  EXPECT_EQ(s.ran, 7u);
  EXPECT_EQ(s.distributions, 1u);
  EXPECT_EQ(testing::Records(Dir("cut")), testing::Records(Dir("full")));
  EXPECT_EQ(ReadJsonFile(Dir("cut") + "/status.json")["state"], "done");
  EXPECT_EQ(ReadJsonFile(Dir("cut") + "/manifest.json")["sessions"].size(), 2u);
  // Resuming a finished run does nothing.
  EXPECT_EQ(RunSmall(Dir("cut"), 2, {}, true).ran, 0u);
  EXPECT_EQ(testing::Records(Dir("cut")), testing::Records(Dir("full")));
}

TEST_F(BatchRunner, ResumeRefusesADifferentSpecOrShard) {
  RunSmall(Dir("a"), 2);
  Json other = testing::SmallSpecJson();
  other["trials"] = 4;
  EXPECT_THROW(RunSmall(Dir("a"), 2, {}, true, other), InputError);
  EXPECT_THROW(RunSmall(Dir("a"), 2, Shard{0, 2}, true), InputError);
}

// A kill between spec.resolved.json and the first manifest.json leaves a directory with nothing
// recorded: --resume starts it again (same spec), or refuses it naming the cause (another spec).
TEST_F(BatchRunner, ResumeRestartsAStartInterruptedBeforeTheManifest) {
  RunSmall(Dir("full"), 2);
  const std::string cut = Dir("cut");
  fs::create_directories(cut + "/distributions");
  fs::copy_file(Dir("full") + "/spec.resolved.json", cut + "/spec.resolved.json");
  { std::ofstream(cut + "/manifest.json.tmp") << "{\"torn"; }
  EXPECT_THROW(RunSmall(cut, 2), InputError);  // without --resume: refused as before
  const RunSummary s = RunSmall(cut, 2, {}, true);
  EXPECT_EQ(s.skipped, 0u);
  EXPECT_EQ(s.ran, 12u);
  EXPECT_EQ(testing::Records(cut), testing::Records(Dir("full")));
  EXPECT_FALSE(fs::exists(cut + "/manifest.json.tmp"));

  const std::string other = Dir("other");
  fs::create_directories(other);
  Json different = ReadJsonFile(Dir("full") + "/spec.resolved.json");
  different["trials"] = 4;
  WriteJsonFile(other + "/spec.resolved.json", different);
  try {
    RunSmall(other, 2, {}, true);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the spec differs from the one this run was started with (an interrupted start"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::exists(other + "/spec.resolved.json"));  // left as it was
  // Anything recorded (here a trials.jsonl) makes it a run directory that needs its manifest.
  { std::ofstream(other + "/trials.jsonl") << ""; }
  EXPECT_THROW(RunSmall(other, 2, {}, true), InputError);
}

TEST_F(BatchRunner, SweepRecordsTheSetting) {
  Json j = testing::SmallSpecJson();
  j["conditions"]["cloths"] = {"No.1"};
  j["conditions"]["lux"] = {700};
  j["trials"] = 1;
  j["sweep"] = {{"population", {10, 16}}};
  j.erase("distributions");
  RunSmall(Dir("s"), 2, {}, false, j);
  const auto records = testing::Records(Dir("s"));
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["trial_id"], "No.1/fluorescent/700lx/r0/t0/population=10");
  EXPECT_EQ(records[1]["setting"], "population=16");
  EXPECT_EQ(records[1]["setting_values"], (Json{{"population", 16}}));
  EXPECT_EQ(records[1]["history"][0][1], 16);  // the initial population's evaluations
}

}  // namespace
}  // namespace photomodel
