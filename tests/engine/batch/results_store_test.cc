#include "engine/batch/results_store.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "tests/engine/batch/batch_test_util.h"

namespace photomodel {
namespace {

TEST(ResultsStore, AppendsOneLinePerRecordAndDropsATornTail) {
  const std::string dir = testing::TempDir("store");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/trials.jsonl";
  {
    TrialAppender a(path);
    a.Append(R"({"trial_id":"a","x":1})");
    a.Append(R"({"trial_id":"b","x":2})");
  }
  EXPECT_EQ(testing::ReadText(path),
            "{\"trial_id\":\"a\",\"x\":1}\n{\"trial_id\":\"b\",\"x\":2}\n");
  // A write torn by a crash: part of a third record, no newline.
  { std::ofstream(path, std::ios::app) << R"({"trial_id":"c","x)"; }
  TrialLog log = ReadTrialLog(path);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.dropped_lines, 1u);
  EXPECT_EQ(log.lines[1], R"({"trial_id":"b","x":2})");
  // Resuming truncates to the last good record before appending.
  {
    TrialAppender a(path, static_cast<long long>(log.good_bytes));
    a.Append(R"({"trial_id":"c","x":3})");
  }
  log = ReadTrialLog(path);
  EXPECT_EQ(log.records.size(), 3u);
  EXPECT_EQ(log.dropped_lines, 0u);
  EXPECT_EQ(log.records[2]["x"], 3);
  std::filesystem::remove_all(dir);
}

TEST(ResultsStore, ACorruptMiddleLineIsReportedAndTheRecordsAroundItAreRead) {
  const std::string dir = testing::TempDir("store2");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/trials.jsonl";
  { std::ofstream(path) << "{\"trial_id\":\"a\"}\n{garbage\n[1]\n{\"trial_id\":\"b\"}\n{\"trial"; }
  const TrialLog log = ReadTrialLog(path);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.lines[1], "{\"trial_id\":\"b\"}");
  EXPECT_EQ(log.line_numbers, (std::vector<size_t>{1, 4}));
  ASSERT_EQ(log.corrupt.size(), 2u);
  EXPECT_EQ(log.corrupt[0].number, 2u);
  EXPECT_EQ(log.corrupt[0].text, "{garbage");
  EXPECT_NE(log.corrupt[0].problem.find("malformed JSON"), std::string::npos);
  EXPECT_EQ(log.corrupt[1].problem, "not a JSON object");
  // Only the last line is torn, and good_bytes ends before it.
  ASSERT_TRUE(log.torn.has_value());
  EXPECT_EQ(log.torn->number, 5u);
  EXPECT_EQ(log.dropped_lines, 3u);
  EXPECT_EQ(log.good_bytes, std::string("{\"trial_id\":\"a\"}\n{garbage\n[1]\n{\"trial_id\":\"b\"}\n").size());
  EXPECT_TRUE(ReadTrialLog(dir + "/missing.jsonl").records.empty());
  std::filesystem::remove_all(dir);
}

// A full disk, made deterministic with a file-size limit (the write fails with EFBIG part-way):
// the failed record is cut off again, so the file keeps only complete records and the next
// append, once there is room, starts on a fresh line.
TEST(ResultsStore, AFailedAppendLeavesNoPartialLine) {
  const std::string dir = testing::TempDir("store_full");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/trials.jsonl";
  const std::string first = R"({"trial_id":"a"})";
  TrialAppender appender(path);
  appender.Append(first);
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = first.size() + 1 + 10;  // room for 10 more bytes only
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  EXPECT_THROW(appender.Append(R"({"trial_id":"b","payload":"more than ten bytes"})"),
               std::runtime_error);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &saved), 0);
  std::signal(SIGXFSZ, previous_handler);
  EXPECT_EQ(testing::ReadText(path), first + "\n");
  appender.Append(R"({"trial_id":"c"})");
  const TrialLog log = ReadTrialLog(path);
  EXPECT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.dropped_lines, 0u);
  std::filesystem::remove_all(dir);
}

TEST(ResultsStore, Status) {
  const std::string dir = testing::TempDir("status");
  std::filesystem::create_directories(dir);
  WriteStatus(dir + "/status.json", "running", 10, 3);
  const Json s = ReadJsonFile(dir + "/status.json");
  EXPECT_EQ(s["state"], "running");
  EXPECT_EQ(s["total"], 10);
  EXPECT_EQ(s["done"], 3);
  EXPECT_EQ(s["updated"].get<std::string>().size(), 20u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace photomodel
