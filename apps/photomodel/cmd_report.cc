// photomodel report: a run directory -> report (tables, figures, Markdown, HTML); or
// --compare RUN_A RUN_B for CI (non-zero exit on regression with --fail-on-regression).
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
#include "engine/batch/output_directory.h"
#include "engine/batch/run_lock.h"
#include "engine/error.h"
#include "reports/report.h"
#include "reports/run_comparison.h"

namespace photomodel::cli {
namespace {

struct ReportArgs {
  std::string run_dir;
  std::optional<std::string> run_b, out, sections;
  std::vector<std::string> tolerances;
  bool compare = false, fail_on_regression = false, gate_time = false, allow_different = false,
       overwrite = false;
};

int Compare(const ReportArgs& args) {
  if (!args.run_b)
    throw InputError("report --compare", "expected two run directories: RUN_DIR (baseline A) RUN_B");
  ComparisonOptions options;
  for (const auto& t : args.tolerances) options.tolerances.Parse(t, "--tolerance");
  options.gate_time = args.gate_time;
  options.allow_different = args.allow_different;
  const RunData a = ReadRun(args.run_dir);
  const RunData b = ReadRun(*args.run_b);
  const RunComparison comparison = CompareRuns(a, b, options);
  const std::string markdown = ComparisonMarkdown(comparison);
  if (args.out)
    WriteText(*args.out, markdown);
  else
    std::cout << markdown;
  const Comparability& k = comparison.comparability;
  if (!k.comparable && !options.allow_different) {
    std::string why;
    for (const auto& p : k.problems) why += (why.empty() ? "" : "; ") + p;
    throw InputError(comparison.run_b, "not comparable with " + comparison.run_a + ": " + why +
                                           " (--allow-different compares them anyway)");
  }
  if (comparison.regression && args.fail_on_regression) {
    std::fprintf(stderr, "photomodel report: regression of %s against %s\n",
                 comparison.run_b.c_str(), comparison.run_a.c_str());
    return kExitRegression;
  }
  return kExitOk;
}


int Report(const ReportArgs& args) {
  if (args.compare) return Compare(args);
  const std::string& run_dir = args.run_dir;
  const std::string out_dir = args.out.value_or("");
  if (!IsRunDirectory(run_dir))
    throw InputError(run_dir, "not a run directory (no spec.resolved.json or manifest.json with a "
                              "spec hash; docs/run_directory.md)");
  RequireOwnOutput(out_dir.empty() ? run_dir + "/report" : out_dir, OutputKind::kReport, true,
                   args.overwrite, "report");
  // No session may be writing the run while it is read (the lock of `run` and `merge`).
  const RunDirectoryLock lock(run_dir, "report", !out_dir.empty());
  std::vector<std::string> sections;
  if (args.sections) {
    std::stringstream list(*args.sections);
    for (std::string id; std::getline(list, id, ',');)
      if (!id.empty()) sections.push_back(id);
    if (sections.empty()) throw InputError("--sections", "expected a comma-separated list of section ids");
  }
  WriteReport(run_dir, out_dir, sections);
  std::printf("report written to %s\n", (out_dir.empty() ? run_dir + "/report" : out_dir).c_str());
  return kExitOk;
}

}  // namespace

Command AddReportCommand(CLI::App& parent) {
  CLI::App* cmd =
      parent.add_subcommand("report", "run directory -> tables, figures, report; --compare");
  cmd->footer(
      "photomodel report RUN_DIR [--out DIR]: the paper's tables and figures, claims C1-C6, pose "
      "accuracy, recognition, GA convergence and time from a run directory "
      "(docs/run_directory.md) -> DIR/index.html, report.md, tables/*.csv, "
      "figures/*.{png,svg,dat,gp}, bop/ (the BOP export, as photomodel export-bop writes it) (DIR "
      "defaults to RUN_DIR/report).\n"
      "photomodel report --compare RUN_DIR RUN_B [--fail-on-regression] [--tolerance ...]: a CI "
      "gate of RUN_B against the baseline RUN_DIR: a comparability table, then success, fitness "
      "and evaluations compared by paired tests over the shared trial ids, overall and per cell, "
      "Holm-corrected (docs/statistics.md); Markdown to stdout (or --out FILE); exit 2 when the "
      "runs are not comparable (other dataset, no shared trial id) without --allow-different, 3 "
      "on regression with --fail-on-regression.");
  auto a = std::make_shared<ReportArgs>();
  cmd->add_option("RUN_DIR", a->run_dir, "the run directory (with --compare: the baseline A)")
      ->required()
      ->type_name("DIR");
  CLI::Option* compare =
      cmd->add_flag("--compare", a->compare, "compare two runs instead of reporting one");
  cmd->add_option("RUN_B", a->run_b, "with --compare: the run compared against RUN_DIR")
      ->type_name("DIR")
      ->needs(compare);
  cmd->add_option("--out", a->out, "report directory (default RUN_DIR/report); with --compare a file")
      ->type_name("DIR");
  cmd->add_option("--sections", a->sections,
                  "only these sections: findings, overview, fitness, claims, distributions, "
                  "pose_accuracy, recognition, convergence, timing, settings, files")
      ->type_name("ID[,ID]")
      ->excludes(compare);
  cmd->add_flag("--fail-on-regression", a->fail_on_regression,
                "with --compare: exit 3 when RUN_B regresses against RUN_DIR")
      ->needs(compare);
  cmd->add_option("--tolerance", a->tolerances,
                  "with --compare: success=0.02 fitness=0.01 evaluations=0.1 time=0.25 alpha=0.05 "
                  "(repeatable)")
      ->type_name("KEY=V[,KEY=V]")
      ->allow_extra_args(false)
      ->needs(compare);
  cmd->add_flag("--gate-time", a->gate_time,
                "with --compare: also gate CPU seconds per evaluation (noise margin: time=)")
      ->needs(compare);
  cmd->add_flag("--allow-different", a->allow_different,
                "with --compare: compare runs of other frames or without shared trial ids (warns)")
      ->needs(compare);
  AddOverwrite(*cmd, a->overwrite, "write into a non-empty --out DIR that is not a report")
      ->excludes(compare);
  return {cmd, [a] { return Report(*a); }};
}

}  // namespace photomodel::cli
