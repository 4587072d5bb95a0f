#include "reports/run_comparability.h"

#include <set>

#include "reports/trial_groups.h"

namespace photomodel {
namespace {

std::string ManifestText(const Json& manifest, const std::string& key) {
  if (!manifest.contains(key)) return "?";
  const Json& v = manifest[key];
  return v.is_string() ? v.get<std::string>() : v.dump();
}

// The job counts of the run's sessions, "2" or "1, 2" after a resume.
std::string Jobs(const Json& manifest) {
  std::set<int> jobs;
  if (manifest.contains("sessions") && manifest["sessions"].is_array())
    for (const auto& s : manifest["sessions"])
      if (s.contains("jobs") && s["jobs"].is_number_integer()) jobs.insert(s["jobs"].get<int>());
  if (jobs.empty()) return "?";
  std::string text;
  for (int j : jobs) text += (text.empty() ? "" : ", ") + std::to_string(j);
  return text;
}

std::string SettingList(const std::vector<TrialRecord>& trials) {
  std::string text;
  for (const auto& s : Settings(trials)) text += (text.empty() ? "" : ", ") + s;
  return text.empty() ? "-" : text;
}

Json OptimizerJson(const Json& spec) {
  Json j = Json::object();
  for (const char* key : {"optimizer", "optimizers", "sweep"})
    if (spec.contains(key) && !(spec[key].is_object() && spec[key].empty())) j[key] = spec[key];
  return j;
}

// The optimizer settings where the two specs differ, "key=value, ..." ("-" when none differ).
std::pair<std::string, std::string> OptimizerDifference(const Json& a, const Json& b) {
  const Json flat_a = OptimizerJson(a).flatten(), flat_b = OptimizerJson(b).flatten();
  std::string text_a, text_b;
  const auto add = [](std::string& text, const std::string& key, const Json& flat) {
    const std::string value = flat.contains(key) ? flat[key].dump() : "(unset)";
    text += (text.empty() ? "" : ", ") + key.substr(1) + "=" + value;
  };
  for (const auto& item : flat_a.items())
    if (!flat_b.contains(item.key()) || flat_b[item.key()] != item.value()) {
      add(text_a, item.key(), flat_a);
      add(text_b, item.key(), flat_b);
    }
  for (const auto& item : flat_b.items())
    if (!flat_a.contains(item.key())) {
      add(text_a, item.key(), flat_a);
      add(text_b, item.key(), flat_b);
    }
  if (text_a.empty()) return {"same", "same"};
  return {text_a, text_b};
}

}  // namespace

Comparability CheckComparability(const RunData& a, const RunData& b, size_t shared_trials) {
  Comparability c;
  c.shared_trials = shared_trials;
  c.only_a = a.trials.size() - shared_trials;
  c.only_b = b.trials.size() - shared_trials;
  const auto add = [&](const std::string& item, const std::string& va, const std::string& vb,
                       bool blocking) {
    ComparabilityRow row{item, va, vb, va == vb, false};
    row.blocking = blocking && !row.same;
    c.rows.push_back(row);
  };
  add("spec hash", ManifestText(a.manifest, "spec_hash"), ManifestText(b.manifest, "spec_hash"),
      false);
  add("dataset hash", ManifestText(a.manifest, "dataset_hash"),
      ManifestText(b.manifest, "dataset_hash"), true);
  add("build commit", ManifestText(a.manifest, "git_commit"), ManifestText(b.manifest, "git_commit"),
      false);
  add("host", ManifestText(a.manifest, "host"), ManifestText(b.manifest, "host"), false);
  add("jobs", Jobs(a.manifest), Jobs(b.manifest), false);
  const auto [optimizer_a, optimizer_b] = OptimizerDifference(a.spec, b.spec);
  add("optimizer settings that differ", optimizer_a, optimizer_b, false);
  add("settings", SettingList(a.trials), SettingList(b.trials), false);
  add("trials", std::to_string(a.trials.size()), std::to_string(b.trials.size()), false);
  c.rows.push_back({"shared trial ids", std::to_string(shared_trials), std::to_string(shared_trials),
                    true, shared_trials == 0});
  for (const auto& row : c.rows)
    if (row.blocking) c.comparable = false;
  if (c.rows[1].blocking)
    c.problems.push_back("the dataset hashes differ: the runs did not search the same frames");
  if (shared_trials == 0)
    c.problems.push_back("no trial ids are shared: no trial of B can be paired with one of A");
  return c;
}

}  // namespace photomodel
