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
#include <memory>
#include <regex>

#include "apps/photomodel/cli_options.h"
#include "apps/photomodel/commands.h"
#include "engine/batch/experiment_spec.h"
#include "engine/error.h"

namespace photomodel::cli {
namespace {

namespace fs = std::filesystem;

struct SlurmArgs {
  std::string spec;
  std::optional<long long> array, cpus_per_task;
  std::optional<std::string> out, partition, time, mem, scripts;
};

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

int Slurm(const SlurmArgs& args) {
  const ExperimentSpec spec = LoadExperimentSpec(args.spec);  // validates
  // Shards run on other nodes; a live dataset is grabbed by one process at the rig.
  if (spec.dataset.contains("live"))
    throw InputError(args.spec + ": dataset.live",
                     "a live dataset is captured by one process; use photomodel run, or capture a "
                     "dataset first and point \"dataset\": {\"path\": ...} at it");
  const long long n = *args.array;
  const long long cpus = args.cpus_per_task.value_or(2);
  const fs::path spec_path = fs::absolute(args.spec);
  const fs::path run_dir = fs::absolute(args.out.value_or("runs/" + spec.name));
  const fs::path shards_dir = run_dir.string() + ".shards";
  const fs::path scripts = fs::absolute(args.scripts.value_or(run_dir.string() + ".slurm"));
  const std::string program = fs::canonical("/proc/self/exe").string();
  CheckPath(spec_path, "SPEC.json", false);
  CheckPath(run_dir, "--out", false);
  CheckPath(scripts / "logs", "--scripts", true);
  CheckPath(program, "the program's path", false);

  std::string header = "#!/bin/bash\n";
  if (args.partition) header += "#SBATCH --partition=" + CheckPartition(*args.partition) + "\n";
  if (args.time) header += "#SBATCH --time=" + CheckTime(*args.time) + "\n";
  if (args.mem) header += "#SBATCH --mem=" + CheckMemory(*args.mem) + "\n";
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
  return kExitOk;
}

}  // namespace

Command AddSlurmCommand(CLI::App& parent) {
  CLI::App* cmd =
      parent.add_subcommand("slurm", "write Slurm array + merge job scripts for a spec");
  cmd->footer(
      "Writes Slurm batch scripts for SPEC: a job array of N shards (photomodel run --shard) and "
      "a dependent job that merges them into RUN_DIR (and reports when the spec asks), plus "
      "submit.sh that submits both. Every value written into a script is checked against "
      "Slurm's syntax and shell-quoted.");
  auto a = std::make_shared<SlurmArgs>();
  AddInputFile(*cmd, "SPEC", a->spec, InputKind::kSpec, "experiment spec JSON")->required();
  AddInteger(*cmd, "--array", a->array, 1, 100000, "number of shards (array tasks)")->required();
  cmd->add_option("--out", a->out,
                  "merged run directory (default runs/<spec name>); shards go to RUN_DIR.shards/")
      ->type_name("RUN_DIR");
  AddInteger(*cmd, "--cpus-per-task", a->cpus_per_task, 1, kMaxJobs,
             "CPUs per array task, used as run's --jobs (default 2)");
  cmd->add_option("--partition", a->partition, "Slurm partition")->type_name("NAME");
  cmd->add_option("--time", a->time, "time limit per task (e.g. 02:00:00)")->type_name("LIMIT");
  cmd->add_option("--mem", a->mem, "memory per task (e.g. 4G)")->type_name("SIZE");
  cmd->add_option("--scripts", a->scripts, "where to write the scripts (default RUN_DIR.slurm/)")
      ->type_name("DIR");
  return {cmd, [a] { return Slurm(*a); }};
}

}  // namespace photomodel::cli
