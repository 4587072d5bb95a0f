#include "engine/batch/run_directory.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "engine/batch/output_directory.h"
#include "engine/error.h"

namespace photomodel {
namespace {

namespace fs = std::filesystem;

bool HasEntries(const std::string& dir, bool ignore_lock) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (!(ignore_lock && entry.path().filename() == kRunLockName)) return true;
  return false;
}

// "x.tmp" (older versions) or "x.tmp.<pid>": left by a session that was killed mid-write. Only
// called with the lock held, so no live session owns them.
bool IsTemporaryName(const std::string& name) {
  const size_t at = name.rfind(".tmp");
  if (at == std::string::npos || at == 0) return false;
  const std::string rest = name.substr(at + 4);
  if (rest.empty()) return true;
  return rest[0] == '.' && rest.size() > 1 &&
         rest.find_first_not_of("0123456789", 1) == std::string::npos;
}

void RemoveStaleTemporaries(const std::string& dir) {
  for (const char* sub : {"", "distributions", "models"}) {
    const fs::path d = fs::path(dir) / sub;
    std::error_code ec;
    if (!fs::is_directory(d, ec)) continue;
    for (const auto& entry : fs::directory_iterator(d))
      if (entry.is_regular_file() && IsTemporaryName(entry.path().filename().string()))
        fs::remove(entry.path(), ec);
  }
}

// Only what a start writes before its first manifest.json: the lock, spec.resolved.json and an
// empty distributions/ (temporary files are gone by now).
bool NothingRecorded(const std::string& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name == "spec.resolved.json" || name == kRunLockName) continue;
    if (name == "distributions" && entry.is_directory() && fs::is_empty(entry.path())) continue;
    return false;
  }
  return true;
}

std::string Quoted(const std::string& s) { return "\"" + s + "\""; }

// "a, b, c and 7 more" of at most `shown` names.
std::string Some(const std::vector<std::string>& names, size_t shown = 5) {
  std::string out;
  for (size_t i = 0; i < names.size() && i < shown; ++i)
    out.append(i ? ", " : "").append(names[i]);
  if (names.size() > shown) out.append(" and ").append(std::to_string(names.size() - shown)).append(" more");
  return out;
}

}  // namespace

std::shared_ptr<RunDirectoryLock> ClaimRunDirectory(const std::string& dir, bool resume) {
  if (dir.empty()) throw InputError("--out", "no run directory given");
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  if (exists && !fs::is_directory(dir, ec)) throw InputError(dir, "exists and is not a directory");
  // Nothing is written into a directory that is not a run's (a dataset, a report, a home).
  if (exists && HasEntries(dir, false) && !IsRunDirectory(dir))
    throw InputError(dir, "exists, is not empty and is not a run directory (no spec.resolved.json, "
                          "run.lock or manifest.json with a spec hash); choose another --out");
  bool created = false;
  if (!exists) {
    created = fs::create_directories(dir, ec);
    if (ec) throw InputError(dir, "cannot create the run directory: " + ec.message());
  }
  auto lock = std::make_shared<RunDirectoryLock>(dir, "run");
  if (created) lock->RemoveIfUnused();
  RemoveStaleTemporaries(dir);  // a killed session's; nobody else's with the lock held
  if (!resume && HasEntries(dir, true))
    throw InputError(dir,
                     "run directory exists and is not empty (use --resume to continue it, "
                     "or choose another --out)");
  return lock;
}

RunDirectory::RunDirectory(const std::string& dir, bool resume, const RunPlan& plan,
                           std::FILE* warn, std::shared_ptr<RunDirectoryLock> claimed)
    : dir_(dir),
      trials_path_(dir + "/trials.jsonl"),
      manifest_path_(dir + "/manifest.json"),
      status_path_(dir + "/status.json"),
      planned_(plan.trial_ids) {
  for (size_t i = 0; i < planned_.size(); ++i) order_[planned_[i]] = i;
  if (claimed && claimed->dir() != dir)
    throw std::logic_error("RunDirectory: the lock of " + claimed->dir() + " given for " + dir);
  lock_ = claimed ? std::move(claimed) : ClaimRunDirectory(dir, resume);
  OpenExisting(plan);
  fs::create_directories(DistributionsDir());
  Recover(warn);
  appender_ = std::make_unique<TrialAppender>(trials_path_);
}

// Only with `resume` (ClaimRunDirectory refused an existing run otherwise).
void RunDirectory::OpenExisting(const RunPlan& plan) {
  bool existing = HasEntries(dir_, true);
  // A start interrupted between spec.resolved.json and the first manifest.json recorded nothing:
  // resuming it is starting it again, provided the spec is the same.
  if (existing && !fs::exists(manifest_path_) && NothingRecorded(dir_)) {
    const std::string spec_path = dir_ + "/spec.resolved.json";
    if (fs::exists(spec_path)) {
      Json previous;
      try {
        previous = ReadJsonFile(spec_path, InputKind::kSpec);
      } catch (const InputError&) {  // unreadable: not this spec either
      }
      if (previous != plan.resolved_spec)
        throw InputError(dir_, "the spec differs from the one this run was started with (an "
                               "interrupted start: no manifest.json, another spec.resolved.json); "
                               "start a new run directory");
    }
    // Only the files NothingRecorded accepted (and not the lock): nothing of value is removed.
    for (const auto& entry : fs::directory_iterator(dir_))
      if (entry.path().filename() != kRunLockName) fs::remove_all(entry.path());
    existing = false;
  }
  if (existing) {
    if (!fs::exists(manifest_path_) || !fs::exists(dir_ + "/spec.resolved.json"))
      throw InputError(dir_, "not a run directory (no manifest.json / spec.resolved.json)");
    manifest_ = ReadJsonFile(manifest_path_, InputKind::kManifest);
    if (!manifest_.is_object()) throw InputError(manifest_path_, "expected a JSON object");
    if (manifest_.value("spec_hash", "") != plan.spec_hash)
      throw InputError(dir_, "the spec differs from the one this run was started with (spec hash " +
                                 manifest_.value("spec_hash", std::string("?")) + " there, " +
                                 plan.spec_hash + " now); start a new run directory");
    if (manifest_.value("shard", "") != plan.shard)
      throw InputError(dir_, "this run directory is shard " +
                                 manifest_.value("shard", std::string("?")) + ", not " + plan.shard);
    if (manifest_.value("dataset_hash", "") != plan.dataset_hash)
      throw InputError(dir_, "the dataset differs from the one this run was started with");
    if (!manifest_.contains("sessions") || !manifest_["sessions"].is_array())
      manifest_["sessions"] = Json::array();
  } else {
    WriteJsonFile(dir_ + "/spec.resolved.json", plan.resolved_spec);
    manifest_ = plan.new_manifest;
    manifest_["sessions"] = Json::array();
  }
  manifest_["shard_trials"] = planned_.size();
}

void RunDirectory::Recover(std::FILE* warn) {
  const TrialLog log = ReadTrialLog(trials_path_);
  struct Refused {
    size_t line;
    std::string text;
    std::string problem;
  };
  std::vector<Refused> refused;
  for (const auto& c : log.corrupt) refused.push_back({c.number, c.text, c.problem});
  std::vector<std::string> kept;
  std::map<std::string, size_t> first_line;
  for (size_t i = 0; i < log.records.size(); ++i) {
    const std::string id = log.records[i]["trial_id"].get<std::string>();
    if (!order_.count(id)) {
      refused.push_back({log.line_numbers[i], log.lines[i],
                         "trial " + Quoted(id) + " is not in this run's plan"});
      continue;
    }
    const auto [it, first] = first_line.emplace(id, log.line_numbers[i]);
    if (!first) {
      refused.push_back({log.line_numbers[i], log.lines[i],
                         "a second record of trial " + Quoted(id) + " (the one on line " +
                             std::to_string(it->second) + " is kept)"});
      continue;
    }
    finished_.insert(id);
    kept.push_back(log.lines[i]);
  }
  if (refused.empty() && !log.torn) return;

  // Quarantine first, durably, then rewrite: a crash between the two leaves a line in both places,
  // never in neither.
  if (!refused.empty()) {
    std::sort(refused.begin(), refused.end(),
              [](const Refused& a, const Refused& b) { return a.line < b.line; });
    const std::string quarantine = dir_ + "/" + kQuarantineName;
    TrialAppender out(quarantine);
    const std::string when = IsoTimeUtc();
    for (const auto& r : refused)
      out.Append(Json{{"source", "trials.jsonl"},
                      {"line", r.line},
                      {"problem", r.problem},
                      {"text", r.text},
                      {"quarantined_at", when}}
                     .dump(-1, ' ', false, Json::error_handler_t::replace));
    if (warn) {
      const size_t shown = std::min<size_t>(refused.size(), 10);
      for (size_t i = 0; i < shown; ++i)
        std::fprintf(warn, "run: warning: %s line %zu: %s; moved to %s\n", trials_path_.c_str(),
                     refused[i].line, refused[i].problem.c_str(), quarantine.c_str());
      if (refused.size() > shown)
        std::fprintf(warn, "run: warning: %zu more line(s) of %s moved to %s\n",
                     refused.size() - shown, trials_path_.c_str(), quarantine.c_str());
    }
  }
  if (log.torn && warn)
    std::fprintf(warn, "run: dropped the torn last line %zu of %s (an interrupted write; its trial "
                       "runs again)\n",
                 log.torn->number, trials_path_.c_str());
  WriteTrialLog(trials_path_, kept);
}

void RunDirectory::BeginSession(const Json& session) {
  manifest_["state"] = "running";
  manifest_["sessions"].push_back(session);
  WriteJsonFile(manifest_path_, manifest_);
  WriteStatus(status_path_, "running", planned_.size(), finished_.size());
}

void RunDirectory::Append(const std::string& record) { appender_->Append(record); }

void RunDirectory::UpdateStatus(size_t done) {
  WriteStatus(status_path_, "running", planned_.size(), done);
}

void RunDirectory::Finalize(const Json& session_end) {
  const TrialLog log = ReadTrialLog(trials_path_);
  std::vector<std::string> by_plan(planned_.size());
  std::vector<std::string> foreign, duplicates, missing;
  for (size_t i = 0; i < log.records.size(); ++i) {
    const std::string id = log.records[i]["trial_id"].get<std::string>();
    const auto it = order_.find(id);
    if (it == order_.end()) {
      foreign.push_back(id);
    } else if (!by_plan[it->second].empty()) {
      duplicates.push_back(id);
    } else {
      by_plan[it->second] = log.lines[i];
    }
  }
  for (size_t i = 0; i < planned_.size(); ++i)
    if (by_plan[i].empty()) missing.push_back(planned_[i]);
  if (!foreign.empty() || !duplicates.empty() || !missing.empty() || log.dropped_lines) {
    std::string what;
    auto add = [&](const std::string& part) { what.append(what.empty() ? "" : "; ").append(part); };
    if (!missing.empty())
      add(std::to_string(missing.size()) + " planned trial(s) missing (" + Some(missing) + ")");
    if (!duplicates.empty())
      add(std::to_string(duplicates.size()) + " recorded twice (" + Some(duplicates) + ")");
    if (!foreign.empty())
      add(std::to_string(foreign.size()) + " not in the plan (" + Some(foreign) + ")");
    if (log.dropped_lines) add(std::to_string(log.dropped_lines) + " line(s) that are not records");
    throw std::runtime_error(trials_path_ + ": the finished run does not hold each of its " +
                             std::to_string(planned_.size()) +
                             " planned trials exactly once: " + what +
                             "; the file is left as it is (photomodel run --resume repairs it)");
  }
  WriteTrialLog(trials_path_, by_plan);
  WriteStatus(status_path_, "done", planned_.size(), by_plan.size());
  manifest_["state"] = "done";
  manifest_["end_time"] = IsoTimeUtc();
  Json& last = manifest_["sessions"].back();
  last["end_time"] = manifest_["end_time"];
  for (const auto& item : session_end.items()) last[item.key()] = item.value();
  WriteJsonFile(manifest_path_, manifest_);
}

}  // namespace photomodel
