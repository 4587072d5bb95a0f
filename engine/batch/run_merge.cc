#include "engine/batch/run_merge.h"

#include <algorithm>
#include <climits>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "engine/batch/manifest.h"
#include "engine/batch/output_directory.h"
#include "engine/batch/run_cost.h"
#include "engine/batch/run_lock.h"
#include "engine/batch/trial_expansion.h"
#include "engine/batch/results_store.h"
#include "engine/batch/run_models.h"
#include "engine/batch/trial_record.h"
#include "engine/error.h"
#include "engine/json_reader.h"

namespace photomodel {

namespace fs = std::filesystem;

namespace {

// Empty apart from the lock a refused or interrupted merge may have left.
void RequireEmptyOutput(const std::string& out_dir) {
  std::error_code ec;
  if (!fs::exists(out_dir, ec)) return;
  for (const auto& entry : fs::directory_iterator(out_dir))
    if (entry.path().filename() != kRunLockName)
      throw InputError(out_dir, "output directory exists and is not empty");
}

// The fields of a shard's manifest.json that merge relies on, type-checked: a hand-edited
// manifest is bad input (exit 2) naming the file and key.
struct ShardManifest {
  Json json;
  std::string spec_hash, dataset_hash, start_time, end_time;
  Shard shard;
  size_t total_trials = 0;
};

ShardManifest ReadShardManifest(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  ShardManifest m;
  m.json = ReadJsonFile(path, InputKind::kManifest);
  const JsonReader reader(m.json, path);
  reader.RequireObject();
  m.spec_hash = reader.String("spec_hash", "");
  m.dataset_hash = reader.String("dataset_hash", "");
  m.start_time = reader.String("start_time", "");
  m.end_time = reader.String("end_time", "");
  m.shard = ParseShard(reader.String("shard", "0/1"), reader.Where("shard"));
  m.total_trials = static_cast<size_t>(
      reader.IntegerIn("total_trials", 0, static_cast<int>(kMaxPlannedTrials), 0));
  return m;
}

}  // namespace

MergeSummary MergeRuns(const std::string& out_dir, const std::vector<std::string>& shard_dirs) {
  if (shard_dirs.empty()) throw InputError("merge", "no shard directories given");
  RequireEmptyOutput(out_dir);
  // No shard may be written (a --resume) while it is read, and no second merge may write OUT.
  std::vector<std::unique_ptr<RunDirectoryLock>> locks;
  std::set<std::string> locked;
  for (const auto& d : shard_dirs) {
    if (!IsRunDirectory(d)) throw InputError(d, "not a run directory (no spec.resolved.json)");
    if (locked.insert(fs::weakly_canonical(d).string()).second)
      locks.push_back(std::make_unique<RunDirectoryLock>(d, "merge (reading)", true));
  }
  std::vector<ShardManifest> manifests;
  for (const auto& d : shard_dirs) {
    manifests.push_back(ReadShardManifest(d));
    const std::string status_path = d + "/status.json";
    const Json status = ReadJsonFile(status_path);
    const std::string state = JsonReader(status, status_path).String("state", "?");
    if (state != "done")
      throw InputError(d, "shard is not finished (status.json state \"" + state +
                              "\"); resume it with photomodel run --resume");
  }
  const ShardManifest& first = manifests[0];
  std::set<int> shard_indices;
  const int shard_count = first.shard.count;
  for (size_t i = 0; i < manifests.size(); ++i) {
    const ShardManifest& m = manifests[i];
    if (m.spec_hash != first.spec_hash || m.dataset_hash != first.dataset_hash)
      throw InputError(shard_dirs[i], std::string(m.spec_hash != first.spec_hash ? "spec_hash"
                                                                                 : "dataset_hash") +
                                          " differs from " + shard_dirs[0] +
                                          ": shards of different runs cannot be merged");
    const std::string shard =
        std::to_string(m.shard.index) + "/" + std::to_string(m.shard.count);
    if (m.shard.count != shard_count)
      throw InputError(shard_dirs[i], "shard " + shard + " does not match the shard count " +
                                          std::to_string(shard_count));
    if (!shard_indices.insert(m.shard.index).second)
      throw InputError(shard_dirs[i], "shard " + shard + " given twice");
  }
  if (static_cast<int>(shard_indices.size()) != shard_count) {
    std::string missing;
    for (int k = 0; k < shard_count; ++k)
      if (!shard_indices.count(k))
        missing.append(" ")
            .append(std::to_string(k))
            .append("/")
            .append(std::to_string(shard_count));
    throw InputError("merge", "missing shard(s):" + missing);
  }

  // Records: union, ordered by expansion index; a trial recorded twice must agree.
  std::map<std::string, std::pair<Json, std::string>> by_id;
  std::vector<std::pair<int, std::string>> ordered;
  for (const auto& d : shard_dirs) {
    const TrialLog log = ReadTrialLog(d + "/trials.jsonl");
    if (log.dropped_lines)
      throw InputError(d + "/trials.jsonl", "has torn records; resume the shard first");
    for (size_t i = 0; i < log.records.size(); ++i) {
      const std::string id = log.records[i]["trial_id"].get<std::string>();
      auto it = by_id.find(id);
      if (it != by_id.end()) {
        if (WithoutTimings(it->second.first) != WithoutTimings(log.records[i]))
          throw InputError(d,
                           "trial " + id + " is recorded with a different result in another shard");
        continue;
      }
      by_id.emplace(id, std::make_pair(log.records[i], log.lines[i]));
      const std::string where = d + "/trials.jsonl:" + std::to_string(log.line_numbers[i]);
      ordered.emplace_back(JsonReader(log.records[i], where).IntegerIn("index", 0, INT_MAX, 0),
                           log.lines[i]);
    }
  }
  const size_t total = first.total_trials;
  if (ordered.size() != total)
    throw InputError("merge", "the shards hold " + std::to_string(ordered.size()) +
                                  " trials, the run has " + std::to_string(total));
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir, "cannot create the output directory: " + ec.message());
  locks.push_back(std::make_unique<RunDirectoryLock>(out_dir, "merge"));
  RequireEmptyOutput(out_dir);  // again, under the lock: another merge may have been first
  fs::create_directories(out_dir + "/distributions");
  fs::copy_file(shard_dirs[0] + "/spec.resolved.json", out_dir + "/spec.resolved.json");
  std::vector<std::string> lines;
  for (auto& o : ordered) lines.push_back(std::move(o.second));
  WriteTrialLog(out_dir + "/trials.jsonl", lines);

  MergeSummary summary;
  summary.shards = shard_dirs.size();
  summary.trials = lines.size();
  for (const auto& d : shard_dirs) {
    CopyRunModels(d, out_dir);
    const fs::path dist = fs::path(d) / "distributions";
    if (!fs::exists(dist)) continue;
    for (const auto& entry : fs::directory_iterator(dist)) {
      if (entry.path().extension() != ".json") continue;
      const fs::path target = fs::path(out_dir) / "distributions" / entry.path().filename();
      if (fs::exists(target)) continue;
      fs::copy_file(entry.path(), target);
      ++summary.distributions;
    }
  }

  Json manifest = ProvenanceJson();
  for (const char* key : {"format_version", "experiment", "spec_source", "spec_hash", "dataset",
                          "dataset_hash", "total_trials"})
    if (first.json.contains(key)) manifest[key] = first.json[key];
  manifest["shard"] = "0/1";
  manifest["shard_trials"] = lines.size();
  std::string start = first.start_time, end = first.end_time;
  for (const auto& shard : manifests) {
    if (start.empty() || (!shard.start_time.empty() && shard.start_time < start))
      start = shard.start_time;
    end = std::max(end, shard.end_time);
  }
  manifest["start_time"] = start;
  manifest["end_time"] = end;
  manifest["merged_at"] = IsoTimeUtc();
  manifest["state"] = "done";
  manifest["merged_from"] = Json::array();
  for (size_t i = 0; i < manifests.size(); ++i)
    manifest["merged_from"].push_back(
        Json{{"directory", shard_dirs[i]}, {"manifest", manifests[i].json}});
  WriteJsonFile(out_dir + "/manifest.json", manifest);
  WriteStatus(out_dir + "/status.json", "done", lines.size(), lines.size());
  return summary;
}

}  // namespace photomodel
