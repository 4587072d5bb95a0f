#include "reports/run_reader.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "engine/error.h"
#include "engine/input_file.h"
#include "engine/json_reader.h"

namespace photomodel {
namespace fs = std::filesystem;

TrialsFile ReadTrialsFile(const std::string& path) {
  // The same gate as the runner's reader: a regular file within the trial log's cap.
  const std::string text = ReadInputFile(path, InputKind::kTrialLog);

  TrialsFile out;
  std::set<std::string> ids;
  size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    ++line_number;
    const size_t end = text.find('\n', start);
    const bool complete = end != std::string::npos;
    const std::string line = text.substr(start, complete ? end - start : std::string::npos);
    start = complete ? end + 1 : text.size();
    const bool last = start >= text.size();
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      continue;
    }
    const std::string where = path + ":" + std::to_string(line_number);
    if (!complete) {  // a torn write: the record never finished
      out.torn_last_line = true;
      break;
    }
    // A crash can leave an unfinished last line; that is a syntax error, never a duplicate key or
    // any other well-formed JSON, which is refused wherever it is.
    if (last && !Json::accept(line)) {
      out.torn_last_line = true;
      break;
    }
    const Json json = ParseJsonText(line, where);  // throws naming the file and line
    const JsonReader reader(json, where);
    TrialRecord record = TrialRecordFromJson(reader);
    record.line = line_number;
    if (!ids.insert(record.trial_id).second)
      throw InputError(where + ": trial_id",
                       "duplicate trial_id \"" + record.trial_id + "\", expected each trial once");
    out.trials.push_back(std::move(record));
  }
  return out;
}

RunStatus ReadRunStatus(const std::string& path) {
  const Json json = ReadJsonFile(path);
  const JsonReader r(json, path);
  RunStatus s;
  s.state = r.String("state");
  if (s.state != "running" && s.state != "done")
    r.Fail("state", "\"" + s.state + "\", expected \"running\" or \"done\"");
  s.total = r.IntegerIn("total", 0, 1 << 30);
  s.done = r.IntegerIn("done", 0, 1 << 30);
  s.updated = r.String("updated", "");
  return s;
}

RunData ReadRun(const std::string& run_dir) {
  if (!fs::is_directory(run_dir))
    throw InputError(run_dir, "not a directory, expected a run directory (docs/run_directory.md)");
  RunData run;
  run.dir = run_dir;
  const fs::path dir(run_dir);

  run.spec = ReadJsonFile((dir / "spec.resolved.json").string());
  if (!run.spec.is_object())
    throw InputError((dir / "spec.resolved.json").string(), "expected a JSON object");

  const fs::path manifest = dir / "manifest.json";
  if (fs::exists(manifest)) {
    run.manifest = ReadJsonFile(manifest.string());
    if (!run.manifest.is_object()) throw InputError(manifest.string(), "expected a JSON object");
  } else {
    run.warnings.push_back("manifest.json is missing: no provenance");
  }

  const fs::path status = dir / "status.json";
  if (fs::exists(status)) {
    run.status = ReadRunStatus(status.string());
  } else {
    run.status.state = "unknown";
    run.warnings.push_back("status.json is missing: completeness unknown");
  }

  TrialsFile trials = ReadTrialsFile((dir / "trials.jsonl").string());
  run.trials = std::move(trials.trials);
  if (trials.torn_last_line)
    run.warnings.push_back("trials.jsonl: the last line is a torn write and was ignored");
  if (run.status.state == "running")
    run.warnings.push_back("the run is still running (" + std::to_string(run.status.done) + " of " +
                           std::to_string(run.status.total) + " trials): this report is partial");
  else if (run.status.state == "done" && static_cast<int>(run.trials.size()) != run.status.total)
    run.warnings.push_back("status.json says " + std::to_string(run.status.total) +
                           " trials but trials.jsonl has " + std::to_string(run.trials.size()));

  const fs::path distributions = dir / "distributions";
  if (fs::is_directory(distributions)) {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(distributions))
      if (entry.is_regular_file() && entry.path().extension() == ".json")
        files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) run.distributions.push_back(ReadDistributionFile(f));
  }

  const fs::path models = dir / "models";
  if (fs::is_directory(models)) {
    for (const auto& entry : fs::directory_iterator(models))
      if (entry.is_regular_file() && entry.path().extension() == ".json")
        run.models[entry.path().stem().string()] = LoadModel(entry.path().string());
  } else {
    run.warnings.push_back(
        "models/ is missing (a run older than the models in the format): no ADD, MSSD or MSPD");
  }
  if (fs::exists(dir / "rig.json"))
    run.rig = LoadRig((dir / "rig.json").string());
  else
    run.warnings.push_back("rig.json is missing: no MSPD");
  return run;
}

}  // namespace photomodel
