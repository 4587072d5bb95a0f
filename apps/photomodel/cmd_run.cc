// photomodel run: a declarative experiment (experiments/README.md) -> a run directory
// (docs/run_directory.md). Crash-safe and resumable; --shard for clusters (photomodel merge).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/photomodel/cli_options.h"
#include "apps/photomodel/commands.h"
#include "datasets/frame_source_factory.h"
#include "engine/batch/batch_runner.h"
#include "engine/batch/experiment_spec.h"
#include "engine/batch/run_cost.h"
#include "engine/batch/run_directory.h"
#include "engine/batch/run_lock.h"
#include "engine/batch/synthetic_frame_source.h"
#include "engine/batch/thread_pool.h"
#include "engine/error.h"
#include "hw/session/live_experiment_source.h"
#include "reports/report.h"

namespace photomodel::cli {
namespace {

struct RunArgs {
  std::string spec;
  std::optional<std::string> out, shard;
  std::optional<long long> jobs;
  bool resume = false, check = false, quiet = false, yes = false;
};

// The spec's "dataset": {"path": DIR} and {"simulate": {...}} through datasets/, the built-in
// {"synthetic": {...}} (ideal renderer, engine/batch/synthetic_frame_source.h) and {"live": {...}}
// (cameras, prompts on stderr, recorded into RUN_DIR/live_dataset; hw/README.md).
std::unique_ptr<FrameSource> OpenDataset(const ExperimentSpec& spec, const std::string& base_dir,
                                         const std::string& run_dir) {
  const JsonReader reader(spec.dataset, spec.source, "dataset");
  // Every kind this command knows, so a misspelt one is named against all of them.
  reader.RejectUnknownKeys({"path", "simulate", "synthetic", "live"});
  if (spec.dataset.contains("synthetic"))
    return std::make_unique<SyntheticFrameSource>(
        SyntheticSourceOptionsFromJson(reader.Child("synthetic")));
  if (spec.dataset.contains("live")) {
    reader.RejectUnknownKeys({"live"});
    return OpenLiveExperimentSource(reader.Child("live"), base_dir, run_dir + "/live_dataset",
                                    std::cin, std::cerr);
  }
  return OpenFrameSource(reader, base_dir);
}

int RunCommand(const RunArgs& args) {
  const std::string& spec_path = args.spec;
  ExperimentSpec spec = LoadExperimentSpec(spec_path);

  RunOptions options;
  options.jobs = static_cast<int>(args.jobs.value_or(0));
  if (args.shard) options.shard = ParseShard(*args.shard, "--shard");
  options.resume = args.resume;
  std::string default_out = "runs/" + spec.name;
  if (options.shard.count > 1)
    default_out += "/shard_" + std::to_string(options.shard.index) + "_of_" +
                   std::to_string(options.shard.count);
  options.out_dir = args.out.value_or(default_out);
  options.log = args.quiet ? nullptr : stderr;
  options.terminal = isatty(STDERR_FILENO) == 1;
  // Before any setup and any output: an existing --out without --resume, a directory that is not
  // a run's, or one another session holds is refused now, not after the dataset is opened (or
  // simulated) and the header printed. --check writes nothing and claims nothing.
  if (!args.check) options.claimed = ClaimRunDirectory(options.out_dir, options.resume);

  const std::string base_dir = std::filesystem::path(spec_path).parent_path().string();
  std::unique_ptr<FrameSource> source =
      OpenDataset(spec, base_dir.empty() ? "." : base_dir, options.out_dir);
  if (spec.dataset.contains("live")) {
    // One lab, one rig: the frames are grabbed by this process, in order, with the operator.
    if (options.shard.count > 1)
      throw InputError("--shard", "a live dataset is captured by one process; run it unsharded");
    options.terminal = false;  // a progress line would overwrite the operator's prompts
  }

  {
    ExperimentSpec resolved =
        spec;  // reports a spec that does not fit the dataset before any output
    ResolveConditions(resolved, source->Keys());
    const RunCost cost = EstimateRunCost(resolved, source->Keys());
    RequirePlanWithinLimits(cost, resolved);
    if (args.check) {
      std::printf("%s: valid; %.0f trials (%zu sweep points), dataset: %s\nplanned: %s\n",
                  spec_path.c_str(), cost.trials, ExpandSweep(resolved).size(),
                  source->Describe().c_str(), DescribeRunCost(cost).c_str());
      if (cost.CpuSeconds() > kCpuBudgetSeconds)
        std::printf("above the budget of %.3g CPU hours: `photomodel run` needs --yes to start it\n",
                    kCpuBudgetSeconds / 3600);
      return kExitOk;
    }
    RequireWithinBudget(cost, resolved, args.yes);
  }
  if (options.log)
    std::fprintf(options.log, "run %s: dataset %s, %d jobs, out %s\n", spec.name.c_str(),
                 source->Describe().c_str(),
                 options.jobs > 0 ? options.jobs : ThreadPool::DefaultThreads(),
                 options.out_dir.c_str());
  const bool want_report = spec.outputs.value("report", false);
  const RunSummary summary = RunExperiment(spec, *source, options);
  std::printf(
      "%s: %zu trials (%zu run now, %zu already recorded), %zu distribution frames, %.1f s\n",
      options.out_dir.c_str(), summary.total, summary.ran, summary.skipped, summary.distributions,
      summary.wall_seconds);
  if (want_report && options.shard.count == 1) {
    // Still under this session's lock: no other session writes the run while it is reported.
    WriteReport(options.out_dir, "");
    std::printf("report written to %s/report (index.html, report.md)\n", options.out_dir.c_str());
  }
  return kExitOk;
}

}  // namespace

Command AddRunCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand(
      "run", "run an experiment spec -> run directory (resumable, --shard)");
  cmd->footer(
      "Runs an experiment spec (experiments/*.json) and writes a run directory "
      "(docs/run_directory.md): spec.resolved.json, manifest.json, trials.jsonl, status.json, "
      "distributions/. --check prints the planned trials, fitness evaluations and estimated CPU "
      "time; a plan above the CPU budget (docs/run_directory.md, \"Limits on a plan\") needs "
      "--yes.");
  auto a = std::make_shared<RunArgs>();
  AddInputFile(*cmd, "SPEC", a->spec, InputKind::kSpec, "experiment spec JSON")->required();
  cmd->add_option("--out", a->out,
                  "run directory (default runs/<spec name>, or runs/<name>/shard_K_of_N, "
                  "relative to the current directory)")
      ->type_name("RUN_DIR");
  AddJobs(*cmd, a->jobs, "worker threads (default: hardware concurrency)");
  cmd->add_option("--shard", a->shard,
                  "run only shard K of N (0 <= K < N); combine with photomodel merge")
      ->type_name("K/N");
  cmd->add_flag("--resume", a->resume,
                "continue an interrupted run in RUN_DIR (skips recorded trials)");
  cmd->add_flag(
      "--check", a->check,
      "validate the spec and the dataset, print the planned trials, fitness evaluations and CPU "
      "time, run nothing");
  cmd->add_flag("--yes", a->yes, "start a plan above the CPU budget");
  AddQuiet(*cmd, a->quiet, "no progress output");
  return {cmd, [a] { return RunCommand(*a); }};
}

}  // namespace photomodel::cli
