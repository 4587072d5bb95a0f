// The run directory's rules (engine/batch/run_directory.h): the session lock, what a resume keeps
// and quarantines, and the final check of the records against the plan.
#include "engine/batch/run_directory.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "engine/batch/batch_runner.h"
#include "engine/error.h"
#include "tests/engine/batch/batch_test_util.h"

namespace photomodel {
namespace {

namespace fs = std::filesystem;

RunSummary RunSmall(const std::string& dir, bool resume, std::FILE* warn = nullptr,
                    std::shared_ptr<RunDirectoryLock> claimed = nullptr) {
  SyntheticFrameSource source(testing::SmallSourceOptions());
  RunOptions o;
  o.claimed = std::move(claimed);
  o.out_dir = dir;
  o.jobs = 2;
  o.resume = resume;
  o.log = nullptr;
  o.warn = warn;
  return RunExperiment(ParseExperimentSpec(testing::SmallSpecJson(), "small.json"), source, o);
}

std::vector<std::string> Lines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path, std::ios::binary);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void WriteLines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  for (const auto& l : lines) out << l << "\n";
}

RunPlan SmallPlan(std::vector<std::string> ids) {
  RunPlan plan;
  plan.resolved_spec = Json{{"name", "plan"}};
  plan.spec_hash = "0123456789abcdef";
  plan.dataset_hash = "fedcba9876543210";
  plan.shard = "0/1";
  plan.new_manifest = Json{{"spec_hash", plan.spec_hash},
                           {"dataset_hash", plan.dataset_hash},
                           {"shard", plan.shard}};
  plan.trial_ids = std::move(ids);
  return plan;
}

class RunDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = testing::TempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Dir(const std::string& name) const { return root_ + "/" + name; }
  std::string root_;
};

TEST_F(RunDirectoryTest, ASecondSessionIsRefusedNamingTheHolder) {
  const std::string dir = Dir("locked");
  fs::create_directories(dir);
  {
    const RunDirectoryLock first(dir, "run");
    try {
      const RunDirectoryLock second(dir, "run");
      FAIL() << "the second lock was granted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("in use by another session (pid " + std::to_string(::getpid()) + " on host "),
                std::string::npos)
          << what;
      EXPECT_NE(what.find(" since 20"), std::string::npos) << what;
    }
  }
  EXPECT_NO_THROW(RunDirectoryLock(dir, "run"));  // released with its holder
}

// Two sessions started at once on one directory (TSan watches the lock and the appends): one
// runs, the other is refused or, if it came after, resumes a finished run; never a lost or a
// doubled record.
TEST_F(RunDirectoryTest, TwoConcurrentSessionsNeverLoseOrDuplicateARecord) {
  RunSmall(Dir("reference"), false);
  const auto expected = testing::Records(Dir("reference"));
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::string dir = Dir("both" + std::to_string(attempt));
    std::atomic<int> refused{0};
    std::thread other([&] {
      try {
        RunSmall(dir, true);
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("in use by another session"), std::string::npos)
            << e.what();
        ++refused;
      }
    });
    try {
      RunSmall(dir, true);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("in use by another session"), std::string::npos)
          << e.what();
      ++refused;
    }
    other.join();
    EXPECT_LE(refused.load(), 1);
    EXPECT_EQ(testing::Records(dir), expected);
  }
}

TEST_F(RunDirectoryTest, ResumeAfterACorruptMiddleLineKeepsEveryGoodRecordByteForByte) {
  RunSmall(Dir("reference"), false);
  const std::string dir = Dir("damaged");
  RunSmall(dir, false);
  const std::string trials = dir + "/trials.jsonl";
  std::vector<std::string> lines = Lines(trials);
  ASSERT_EQ(lines.size(), 12u);
  const std::vector<std::string> good = lines;
  lines[4] = lines[4].substr(0, 40) + "#garbage";  // line 5: complete but not JSON
  Json foreign = Json::parse(lines[0]);
  foreign["trial_id"] = "No.9/led/1lx/r0/t0";
  lines.push_back(foreign.dump());  // line 13: a record of another run
  lines.push_back(lines[1]);        // line 14: a second record of a trial
  WriteLines(trials, lines);
  WriteStatus(dir + "/status.json", "running", 12, 11);

  char* text = nullptr;
  size_t size = 0;
  std::FILE* warn = open_memstream(&text, &size);
  const RunSummary s = RunSmall(dir, true, warn);
  std::fclose(warn);
  const std::string messages(text, size);
  std::free(text);
  EXPECT_EQ(s.skipped, 11u);
  EXPECT_EQ(s.ran, 1u);
  EXPECT_NE(messages.find("trials.jsonl line 5: malformed JSON"), std::string::npos) << messages;
  EXPECT_NE(messages.find("line 13: trial \"No.9/led/1lx/r0/t0\" is not in this run's plan"),
            std::string::npos)
      << messages;
  EXPECT_NE(messages.find("line 14: a second record of trial"), std::string::npos) << messages;

  // Every good record is kept as it was written; only the damaged trial ran again (same result).
  const std::vector<std::string> after = Lines(trials);
  ASSERT_EQ(after.size(), 12u);
  for (size_t i = 0; i < good.size(); ++i) {
    if (i == 4) continue;
    EXPECT_NE(std::find(after.begin(), after.end(), good[i]), after.end()) << "line " << i + 1;
  }
  EXPECT_EQ(testing::Records(dir), testing::Records(Dir("reference")));
  EXPECT_EQ(ReadTrialLog(trials).records.size(), 12u);

  const std::vector<std::string> quarantined = Lines(dir + "/" + kQuarantineName);
  ASSERT_EQ(quarantined.size(), 3u);
  const Json first = Json::parse(quarantined[0]);
  EXPECT_EQ(first["line"], 5);
  EXPECT_EQ(first["text"], lines[4]);
  EXPECT_EQ(first["source"], "trials.jsonl");
  EXPECT_EQ(Json::parse(quarantined[1])["line"], 13);
  EXPECT_EQ(Json::parse(quarantined[2])["line"], 14);
}

TEST_F(RunDirectoryTest, FinalizeFailsLoudlyWhenAPlannedTrialIsMissing) {
  const std::string dir = Dir("plan");
  RunDirectory run(dir, false, SmallPlan({"a", "b", "c"}), nullptr);
  run.BeginSession(Json{{"start_time", "now"}});
  run.Append(R"({"trial_id":"a"})");
  run.Append(R"({"trial_id":"c"})");
  try {
    run.Finalize(Json::object());
    FAIL() << "a run without trial b was finalized";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("1 planned trial(s) missing (b)"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(Lines(dir + "/trials.jsonl"), (std::vector<std::string>{R"({"trial_id":"a"})",
                                                                  R"({"trial_id":"c"})"}));
  run.Append(R"({"trial_id":"b"})");
  run.Finalize(Json::object());
  EXPECT_EQ(Lines(dir + "/trials.jsonl"),
            (std::vector<std::string>{R"({"trial_id":"a"})", R"({"trial_id":"b"})",
                                      R"({"trial_id":"c"})"}));
  EXPECT_EQ(ReadJsonFile(dir + "/status.json")["state"], "done");
}

TEST_F(RunDirectoryTest, ADirectoryThatIsNotARunIsRefusedUntouched) {
  const std::string dir = Dir("dataset");
  fs::create_directories(dir);
  { std::ofstream(dir + "/manifest.json") << R"({"frames": []})"; }
  for (bool resume : {false, true}) {
    EXPECT_THROW(RunDirectory(dir, resume, SmallPlan({"a"}), nullptr), InputError);
    EXPECT_FALSE(fs::exists(dir + "/" + kRunLockName));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  }
}

TEST_F(RunDirectoryTest, TemporaryFilesAreNamedForTheSession) {
  const std::string dir = Dir("tmp");
  fs::create_directories(dir);
  // Left by a killed session: its lock file and a temporary file named for it.
  { std::ofstream(dir + "/" + kRunLockName) << ""; }
  { std::ofstream(dir + "/status.json.tmp.999999") << "{"; }
  RunDirectory run(dir, false, SmallPlan({"a"}), nullptr);
  EXPECT_FALSE(fs::exists(dir + "/status.json.tmp.999999"));
  EXPECT_NE(SessionTempSuffix().find(std::to_string(::getpid())), std::string::npos);
}

// `photomodel run` claims its directory before any setup: an existing run without --resume, or
// one another session holds, is refused then; the claimed lock is the run's, and outlives it.
TEST_F(RunDirectoryTest, AClaimRefusesBeforeSetupAndItsLockIsTheRuns) {
  const std::string dir = Dir("claimed");
  RunSmall(Dir("reference"), false);
  RunSmall(dir, false);
  try {
    ClaimRunDirectory(dir, false);
    FAIL() << "an existing run was claimed without resume";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exists and is not empty (use --resume"), std::string::npos)
        << e.what();
  }
  std::shared_ptr<RunDirectoryLock> lock = ClaimRunDirectory(dir, true);
  EXPECT_THROW(ClaimRunDirectory(dir, true), InputError);  // held: a second session is refused
  EXPECT_THROW(RunSmall(dir, true), InputError);
  RunSmall(dir, true, nullptr, lock);  // the holder's own run goes on under its claim
  EXPECT_EQ(testing::Records(dir), testing::Records(Dir("reference")));
  EXPECT_THROW(RunDirectoryLock(dir, "report"), InputError);  // still held after the run
  lock.reset();
  EXPECT_NO_THROW(RunDirectoryLock(dir, "report"));
  EXPECT_THROW(RunSmall(Dir("other"), false, nullptr, ClaimRunDirectory(dir, true)), std::logic_error);
}

// A session refused after it created its run directory (a spec that does not fit the dataset, a
// plan over the budget) leaves nothing behind; a directory it did not create stays.
TEST_F(RunDirectoryTest, ARefusedSessionLeavesNoDirectoryItCreated) {
  const std::string fresh = Dir("fresh");
  { const auto lock = ClaimRunDirectory(fresh, false); EXPECT_TRUE(fs::exists(fresh + "/" + kRunLockName)); }
  EXPECT_FALSE(fs::exists(fresh));
  const std::string given = Dir("given");
  fs::create_directories(given);
  { const auto lock = ClaimRunDirectory(given, false); }
  EXPECT_TRUE(fs::is_directory(given));
  // A session that wrote something keeps its directory.
  { const auto lock = ClaimRunDirectory(fresh, false); std::ofstream(fresh + "/spec.resolved.json") << "{}"; }
  EXPECT_TRUE(fs::exists(fresh + "/spec.resolved.json"));
}

}  // namespace
}  // namespace photomodel
