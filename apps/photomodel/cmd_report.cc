// photomodel report: a run directory -> report (tables, figures, Markdown, HTML); or
// --compare RUN_A RUN_B for CI (non-zero exit on regression with --fail-on-regression).
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
#include "engine/batch/output_directory.h"
#include "engine/batch/run_lock.h"
#include "engine/error.h"
#include "reports/report.h"
#include "reports/run_comparison.h"

namespace photomodel::cli {
namespace {

// Exit code of a comparison that found a regression under --fail-on-regression.
constexpr int kRegressionExitCode = 3;

int RunCompare(const Args& args) {
  if (args.Positional().size() != 2)
    throw InputError("report --compare", "expected two run directories: RUN_A (baseline) RUN_B");
  ComparisonOptions options;
  for (const auto& t : args.GetAll("tolerance")) options.tolerances.Parse(t, "--tolerance");
  options.gate_time = args.Has("gate-time");
  options.allow_different = args.Has("allow-different");
  const RunData a = ReadRun(args.Positional()[0]);
  const RunData b = ReadRun(args.Positional()[1]);
  const RunComparison comparison = CompareRuns(a, b, options);
  const std::string markdown = ComparisonMarkdown(comparison);
  if (args.Has("out"))
    WriteText(args.Get("out"), markdown);
  else
    std::cout << markdown;
  const Comparability& k = comparison.comparability;
  if (!k.comparable && !options.allow_different) {
    std::string why;
    for (const auto& p : k.problems) why += (why.empty() ? "" : "; ") + p;
    throw InputError(comparison.run_b, "not comparable with " + comparison.run_a + ": " + why +
                                           " (--allow-different compares them anyway)");
  }
  if (comparison.regression && args.Has("fail-on-regression")) {
    std::fprintf(stderr, "photomodel report: regression of %s against %s\n",
                 comparison.run_b.c_str(), comparison.run_a.c_str());
    return kRegressionExitCode;
  }
  return 0;
}

}  // namespace

int RunReport(int argc, char** argv) {
  Args args("report",
            "photomodel report RUN_DIR [--out DIR]: the paper's tables and figures, claims C1-C6, "
            "pose accuracy, recognition, GA convergence and time from a run directory "
            "(docs/run_directory.md) -> DIR/index.html, report.md, tables/*.csv, "
            "figures/*.{png,svg,dat,gp}, bop/ (the BOP export, as photomodel export-bop writes it) "
            "(DIR defaults to RUN_DIR/report).\n"
            "photomodel report --compare RUN_A RUN_B [--fail-on-regression] [--tolerance ...]: "
            "a CI gate of B against baseline A: a comparability table, then success, fitness and "
            "evaluations compared by paired tests over the shared trial ids, overall and per cell, "
            "Holm-corrected (docs/statistics.md); Markdown to stdout (or --out FILE); exit 2 when "
            "the runs are not comparable (other dataset, no shared trial id) without "
            "--allow-different, 3 on regression with --fail-on-regression.",
            {{"out", "DIR", "report directory (default RUN_DIR/report); with --compare a file"},
             {"compare", "", "compare two runs instead of reporting one"},
             {"sections", "ID[,ID]",
              "only these sections: findings, overview, fitness, claims, distributions, "
              "pose_accuracy, recognition, convergence, timing, settings, files"},
             {"fail-on-regression", "", "with --compare: exit 3 when B regresses against A"},
             {"tolerance", "KEY=V[,KEY=V]",
              "with --compare: success=0.02 fitness=0.01 evaluations=0.1 time=0.25 alpha=0.05",
              true},
             {"gate-time", "",
              "with --compare: also gate CPU seconds per evaluation (noise margin: time=)"},
             {"allow-different", "",
              "with --compare: compare runs of other frames or without shared trial ids (warns)"},
             {"overwrite", "", "write into a non-empty --out DIR that is not a report"}},
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  if (args.Has("compare")) return RunCompare(args);
  if (args.Has("fail-on-regression") || args.Has("tolerance") || args.Has("gate-time") ||
      args.Has("allow-different"))
    throw InputError("report",
                     "--fail-on-regression, --tolerance, --gate-time and --allow-different need "
                     "--compare");
  if (args.Positional().size() != 1)
    throw InputError("report", "expected one run directory: photomodel report RUN_DIR [--out DIR]");
  const std::string run_dir = args.Positional()[0];
  const std::string out_dir = args.Get("out", "");
  if (!IsRunDirectory(run_dir))
    throw InputError(run_dir, "not a run directory (no spec.resolved.json or manifest.json with a "
                              "spec hash; docs/run_directory.md)");
  RequireOwnOutput(out_dir.empty() ? run_dir + "/report" : out_dir, OutputKind::kReport, true,
                   args.Has("overwrite"), "report");
  // No session may be writing the run while it is read (the lock of `run` and `merge`).
  const RunDirectoryLock lock(run_dir, "report", !out_dir.empty());
  std::vector<std::string> sections;
  if (args.Has("sections")) {
    std::stringstream list(args.Get("sections"));
    for (std::string id; std::getline(list, id, ',');)
      if (!id.empty()) sections.push_back(id);
    if (sections.empty()) throw InputError("--sections", "expected a comma-separated list of section ids");
  }
  WriteReport(run_dir, out_dir, sections);
  std::printf("report written to %s\n", (out_dir.empty() ? run_dir + "/report" : out_dir).c_str());
  return 0;
}

}  // namespace photomodel::cli
