#include "reports/run_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/error.h"
#include "tests/reports/synthetic_run.h"

namespace photomodel {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class RunReaderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeTempDir("run_reader"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void WriteTrials(const std::string& text) {
    std::ofstream(dir_ + "/trials.jsonl", std::ios::binary) << text;
  }
  std::string Record(int trial) {
    testing::SyntheticRunOptions o;
    return testing::SyntheticTrial("led", "No.3", 0, 400, trial, o).dump();
  }
  std::string dir_;
};

TEST_F(RunReaderTest, ReadsEveryFileOfASyntheticRun) {
  testing::WriteSyntheticRun(dir_, {});
  const RunData run = ReadRun(dir_);
  EXPECT_EQ(run.trials.size(), 2u * 2u * 3u * 3u);
  EXPECT_EQ(run.status.state, "done");
  EXPECT_EQ(run.distributions.size(), 2u * 3u * 2u);
  EXPECT_EQ(run.manifest["git_commit"], "abcdef");
  const TrialRecord& t = run.trials.front();
  EXPECT_EQ(t.cloth, "No.2");
  EXPECT_EQ(t.light_source, "fluorescent");
  EXPECT_EQ(t.seed, 12345678901ull);
  EXPECT_EQ(t.history.size(), 11u);
  EXPECT_TRUE(t.ground_truth.has_value());
  EXPECT_TRUE(t.correct.value());
  EXPECT_EQ(t.model.inner_count, 500);
  ASSERT_EQ(run.warnings.size(), 1u);
  EXPECT_NE(run.warnings[0].find("torn"), std::string::npos);
}

TEST_F(RunReaderTest, DropsATornLastLineWithoutNewline) {
  WriteTrials(Record(0) + "\n" + Record(1) + "\n" + Record(2).substr(0, 50));
  const TrialsFile file = ReadTrialsFile(dir_ + "/trials.jsonl");
  EXPECT_EQ(file.trials.size(), 2u);
  EXPECT_TRUE(file.torn_last_line);
}

TEST_F(RunReaderTest, DropsAnUnparsableLastLineEvenWithNewline) {
  WriteTrials(Record(0) + "\n{\"trial_id\": \n");
  const TrialsFile file = ReadTrialsFile(dir_ + "/trials.jsonl");
  EXPECT_EQ(file.trials.size(), 1u);
  EXPECT_TRUE(file.torn_last_line);
}

TEST_F(RunReaderTest, ADuplicateKeyIsRefusedEvenOnTheLastLine) {
  // Well-formed JSON is never a torn write, so the last line's leniency does not cover it.
  std::string last = Record(1);
  last.insert(1, "\"fitness\": 0.5, ");
  WriteTrials(Record(0) + "\n" + last + "\n");
  const std::string error = ErrorOf([&] { ReadTrialsFile(dir_ + "/trials.jsonl"); });
  EXPECT_NE(error.find("trials.jsonl:2: fitness: key given twice"), std::string::npos) << error;
}

TEST_F(RunReaderTest, CompleteFileIsNotTorn) {
  WriteTrials(Record(0) + "\n" + Record(1) + "\n");
  const TrialsFile file = ReadTrialsFile(dir_ + "/trials.jsonl");
  EXPECT_EQ(file.trials.size(), 2u);
  EXPECT_FALSE(file.torn_last_line);
  EXPECT_EQ(file.trials[1].line, 2);
}

TEST_F(RunReaderTest, BadLineInTheMiddleNamesFileAndLine) {
  WriteTrials(Record(0) + "\n{broken\n" + Record(1) + "\n");
  const std::string error = ErrorOf([&] { ReadTrialsFile(dir_ + "/trials.jsonl"); });
  EXPECT_NE(error.find("trials.jsonl:2"), std::string::npos) << error;
}

TEST_F(RunReaderTest, WrongFieldTypeNamesTheField) {
  Json record = Json::parse(Record(0));
  record["fitness"] = "high";
  WriteTrials(record.dump() + "\n");
  const std::string error = ErrorOf([&] { ReadTrialsFile(dir_ + "/trials.jsonl"); });
  EXPECT_NE(error.find("trials.jsonl:1: fitness"), std::string::npos) << error;
  EXPECT_NE(error.find("expected a number"), std::string::npos) << error;
}

TEST_F(RunReaderTest, MissingRequiredFieldAndBadPoseAreNamed) {
  Json record = Json::parse(Record(0));
  record.erase("cloth");
  WriteTrials(record.dump() + "\n");
  EXPECT_NE(ErrorOf([&] { ReadTrialsFile(dir_ + "/trials.jsonl"); }).find("cloth: missing"),
            std::string::npos);
  record = Json::parse(Record(0));
  record["best_pose"]["e1"] = 3.0;
  WriteTrials(record.dump() + "\n");
  EXPECT_NE(ErrorOf([&] { ReadTrialsFile(dir_ + "/trials.jsonl"); }).find("best_pose.e1"),
            std::string::npos);
}

TEST_F(RunReaderTest, DuplicateTrialIdIsAnError) {
  WriteTrials(Record(0) + "\n" + Record(0) + "\n");
  EXPECT_NE(ErrorOf([&] { ReadTrialsFile(dir_ + "/trials.jsonl"); }).find("duplicate trial_id"),
            std::string::npos);
}

TEST_F(RunReaderTest, MissingSpecAndBadStatusAreNamed) {
  EXPECT_NE(ErrorOf([&] { ReadRun(dir_); }).find("spec.resolved.json"), std::string::npos);
  testing::WriteSyntheticRun(dir_, {});
  WriteJsonFile(dir_ + "/status.json", Json{{"state", "paused"}, {"total", 1}, {"done", 1}});
  EXPECT_NE(ErrorOf([&] { ReadRun(dir_); }).find("status.json: state"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadRun(dir_ + "/nonexistent"); }).find("not a directory"),
            std::string::npos);
}

TEST(DistributionFileTest, ParsesFileNames) {
  auto n = ParseDistributionName("No.11_led_1300lx_angle_z.json");
  ASSERT_TRUE(n);
  EXPECT_EQ(n->cloth, "No.11");
  EXPECT_EQ(n->light_source, "led");
  EXPECT_EQ(n->lux, 1300);
  EXPECT_FALSE(n->xy);
  EXPECT_EQ(n->axis, "z");
  n = ParseDistributionName("my_cloth_fluorescent_100lx_xy.json");
  ASSERT_TRUE(n);
  EXPECT_EQ(n->cloth, "my_cloth");
  EXPECT_TRUE(n->xy);
  EXPECT_FALSE(ParseDistributionName("No.11_led_xy.json"));
}

TEST_F(RunReaderTest, DistributionPeaksAndShapeErrors) {
  testing::WriteSyntheticRun(dir_, {});
  const RunData run = ReadRun(dir_);
  for (const auto& d : run.distributions) {
    if (d.kind == Distribution::Kind::kXy) {
      EXPECT_EQ(d.PeakX(), 0);
      EXPECT_EQ(d.PeakY(), 0);
    }
  }
  WriteJsonFile(dir_ + "/distributions/No.1_led_100lx_xy.json",
                Json{{"kind", "xy"}, {"x_mm", {0, 1}}, {"y_mm", {0}}, {"fitness", {{1.0}}}});
  EXPECT_NE(ErrorOf([&] { ReadRun(dir_); }).find("fitness[0]"), std::string::npos);
}

}  // namespace
}  // namespace photomodel
