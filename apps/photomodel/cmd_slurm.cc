// photomodel slurm: writes an sbatch script for a Slurm job array (one shard per array task) and a
// dependent merge-and-report job, plus submit.sh that submits both.
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/commands.h"
#include "engine/batch/experiment_spec.h"
#include "engine/error.h"

namespace photomodel::cli {
namespace {

namespace fs = std::filesystem;

// `s` with control characters shown as \xNN, for messages.
std::string Printable(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 80)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x", u);
      out += hex;
    } else {
      out.push_back(c);
    }
  }
  return s.size() > 80 ? out + "..." : out;
}

// Single-quoted for the shell: nothing inside is expanded.
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out.append("'\\''");
    else
      out.push_back(c);
  }
  return out + "'";
}

// Values that go on #SBATCH lines, which sbatch reads itself (no shell quoting there): each is
// checked against the syntax Slurm documents (sbatch(1)), so that no value can end the line and
// start a command.
bool AllOf(const std::string& s, const char* allowed_punctuation) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [&](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr(allowed_punctuation, c);
  });
}

// --partition: a name or a comma-separated list of names.
std::string CheckPartition(const std::string& v) {
  if (v.size() > 200 || !AllOf(v, "_-.,") || v.front() == ',' || v.back() == ',')
    throw InputError("--partition", "\"" + Printable(v) +
                                        "\": expected a partition name (letters, digits, '_', '-', "
                                        "'.') or a comma-separated list of them");
  return v;
}

// --time: minutes, minutes:seconds, hours:minutes:seconds, days-hours, days-hours:minutes,
// days-hours:minutes:seconds, or UNLIMITED / INFINITE.
std::string CheckTime(const std::string& v) {
  static const std::regex kTime(
      R"(^(UNLIMITED|INFINITE|\d{1,7}(:\d{1,2}){0,2}|\d{1,5}-\d{1,2}(:\d{1,2}){0,2})$)");
  if (v.size() > 32 || !std::regex_match(v, kTime))
    throw InputError("--time", "\"" + Printable(v) +
                                   "\": expected a Slurm time limit: MINUTES, MM:SS, HH:MM:SS, "
                                   "D-HH, D-HH:MM, D-HH:MM:SS or UNLIMITED");
  return v;
}

// --mem: a positive integer with an optional unit K, M, G or T.
std::string CheckMemory(const std::string& v) {
  static const std::regex kMemory(R"(^[1-9]\d{0,9}[KMGT]?$)");
  if (!std::regex_match(v, kMemory))
    throw InputError("--mem", "\"" + Printable(v) +
                                  "\": expected a positive integer with an optional unit K, M, G "
                                  "or T (e.g. 4G)");
  return v;
}

// Paths on #SBATCH lines (--output) and in the scripts: no control characters (a newline would
// start a new line of the script) and, on #SBATCH lines, no white space (sbatch splits there).
std::string CheckPath(const fs::path& p, const std::string& option, bool on_sbatch_line) {
  const std::string s = p.string();
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f || (on_sbatch_line && (c == ' ' || c == '"' || c == '\'')))
      throw InputError(option, "\"" + Printable(s) + "\": " +
                                   (on_sbatch_line ? "a path on an #SBATCH line must not contain "
                                                     "control characters, spaces or quotes"
                                                   : "a path must not contain control characters"));
  }
  return s;
}

void WriteScript(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path.string(), "cannot write file");
  out << text;
  out.close();
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

}  // namespace

int RunSlurm(int argc, char** argv) {
  Args args("slurm",
            "Write Slurm batch scripts for SPEC.json: a job array of N shards (photomodel run "
            "--shard) and a "
            "dependent job that merges them into RUN_DIR (and reports when the spec asks). Usage: "
            "photomodel "
            "slurm SPEC.json --array N [--out RUN_DIR]",
            {{"array", "N", "number of shards (array tasks)"},
             {"out", "RUN_DIR",
              "merged run directory (default runs/<spec name>); shards go to RUN_DIR.shards/"},
             {"cpus-per-task", "C", "CPUs per array task, used as --jobs (default 2)"},
             {"partition", "NAME", "Slurm partition"},
             {"time", "LIMIT", "time limit per task (e.g. 02:00:00)"},
             {"mem", "SIZE", "memory per task (e.g. 4G)"},
             {"scripts", "DIR", "where to write the scripts (default RUN_DIR.slurm/)"}},
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  if (args.Positional().size() != 1)
    throw InputError("slurm", "expected one SPEC.json (see --help)");
  const ExperimentSpec spec = LoadExperimentSpec(args.Positional()[0]);  // validates
  // Shards run on other nodes; a live dataset is grabbed by one process at the rig.
  if (spec.dataset.contains("live"))
    throw InputError(args.Positional()[0] + ": dataset.live",
                     "a live dataset is captured by one process; use photomodel run, or capture a "
                     "dataset first and point \"dataset\": {\"path\": ...} at it");
  const long n = args.GetInt("array", 0);
  if (n < 1 || n > 100000) throw InputError("--array", "expected an integer 1 ... 100000");
  const long cpus = args.GetInt("cpus-per-task", 2);
  if (cpus < 1 || cpus > 4096)
    throw InputError("--cpus-per-task", "expected an integer 1 ... 4096");
  const fs::path spec_path = fs::absolute(args.Positional()[0]);
  const fs::path run_dir = fs::absolute(args.Get("out", "runs/" + spec.name));
  const fs::path shards_dir = run_dir.string() + ".shards";
  const fs::path scripts = fs::absolute(args.Get("scripts", run_dir.string() + ".slurm"));
  const std::string program = fs::canonical("/proc/self/exe").string();
  CheckPath(spec_path, "SPEC.json", false);
  CheckPath(run_dir, "--out", false);
  CheckPath(scripts / "logs", "--scripts", true);
  CheckPath(program, "the program's path", false);

  std::string header = "#!/bin/bash\n";
  if (args.Has("partition")) header += "#SBATCH --partition=" + CheckPartition(args.Get("partition")) + "\n";
  if (args.Has("time")) header += "#SBATCH --time=" + CheckTime(args.Get("time")) + "\n";
  if (args.Has("mem")) header += "#SBATCH --mem=" + CheckMemory(args.Get("mem")) + "\n";
  fs::create_directories(scripts / "logs");

  const std::string shard_name = "shard_${K}_of_" + std::to_string(n);
  std::string array = header;
  array += "#SBATCH --job-name=pm-" + spec.name + "\n";
  array += "#SBATCH --array=0-" + std::to_string(n - 1) + "\n";
  array += "#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n";
  array += "#SBATCH --output=" + (scripts / "logs").string() + "/shard_%a.log\n";
  array += "set -euo pipefail\n";
  array += "K=${SLURM_ARRAY_TASK_ID}\n";
  array += "OUT=" + Quote(shards_dir.string()) + "/" + shard_name + "\n";
  array += "RESUME=\"\"\n";
  array += "# A requeued or restarted task continues its shard.\n";
  array += "if [ -d \"$OUT\" ] && [ -n \"$(ls -A \"$OUT\")\" ]; then RESUME=--resume; fi\n";
  array += Quote(program) + " run " + Quote(spec_path.string()) + " --out \"$OUT\" --shard \"$K/" +
           std::to_string(n) + "\" --jobs \"${SLURM_CPUS_PER_TASK:-" + std::to_string(cpus) +
           "}\" $RESUME\n";

  std::string merge = header;
  merge += "#SBATCH --job-name=pm-" + spec.name + "-merge\n";
  merge += "#SBATCH --cpus-per-task=1\n";
  merge += "#SBATCH --output=" + (scripts / "logs").string() + "/merge.log\n";
  merge += "set -euo pipefail\n";
  merge += "SHARDS=()\n";
  merge += "for K in $(seq 0 " + std::to_string(n - 1) + "); do SHARDS+=(" +
           Quote(shards_dir.string()) + "/" + shard_name + "); done\n";
  merge += Quote(program) + " merge " + Quote(run_dir.string()) + " \"${SHARDS[@]}\"\n";
  if (spec.outputs.value("report", false))
    merge += Quote(program) + " report " + Quote(run_dir.string()) + "\n";

  std::string submit =
      "#!/bin/bash\n# Submits the shard array and the merge job that waits for it.\nset -euo "
      "pipefail\n";
  submit += "ARRAY=$(sbatch --parsable " + Quote((scripts / "array.sbatch").string()) + ")\n";
  submit += "ARRAY=${ARRAY%%;*}\n";
  submit += "MERGE=$(sbatch --parsable --dependency=afterok:$ARRAY " +
            Quote((scripts / "merge.sbatch").string()) + ")\n";
  submit += "echo \"array job $ARRAY, merge job ${MERGE%%;*}\"\n";

  WriteScript(scripts / "array.sbatch", array);
  WriteScript(scripts / "merge.sbatch", merge);
  WriteScript(scripts / "submit.sh", submit);
  std::printf("wrote %s/{array.sbatch,merge.sbatch,submit.sh}; submit with: %s/submit.sh\n",
              scripts.string().c_str(), scripts.string().c_str());
  return 0;
}

}  // namespace photomodel::cli
