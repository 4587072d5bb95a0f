// photomodel report: a run directory -> report (tables, figures, Markdown, HTML); or
// --compare RUN_A RUN_B for CI (non-zero exit on regression with --fail-on-regression).
#include <cstdio>
#include <iostream>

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
  ComparisonTolerances tolerances;
  for (const auto& t : args.GetAll("tolerance")) tolerances.Parse(t, "--tolerance");
  const RunData a = ReadRun(args.Positional()[0]);
  const RunData b = ReadRun(args.Positional()[1]);
  const RunComparison comparison = CompareRuns(a, b, tolerances);
  const std::string markdown = ComparisonMarkdown(comparison);
  if (args.Has("out"))
    WriteText(args.Get("out"), markdown);
  else
    std::cout << markdown;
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
            "figures/*.{png,svg,dat,gp}, bop_results.csv (DIR defaults to RUN_DIR/report).\n"
            "photomodel report --compare RUN_A RUN_B [--fail-on-regression] [--tolerance ...]: "
            "success rate, fitness and time of B against baseline A with significance tests; "
            "Markdown to stdout (or --out FILE); exit 3 on regression with --fail-on-regression.",
            {{"out", "DIR", "report directory (default RUN_DIR/report); with --compare a file"},
             {"compare", "", "compare two runs instead of reporting one"},
             {"fail-on-regression", "", "with --compare: exit 3 when B regresses against A"},
             {"tolerance", "KEY=V[,KEY=V]",
              "with --compare: success=0.05 fitness=0.05 time=0.25 alpha=0.05", true},
             {"overwrite", "", "write into a non-empty --out DIR that is not a report"}},
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  if (args.Has("compare")) return RunCompare(args);
  if (args.Has("fail-on-regression") || args.Has("tolerance"))
    throw InputError("report", "--fail-on-regression and --tolerance need --compare");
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
  WriteReport(run_dir, out_dir);
  std::printf("report written to %s\n", (out_dir.empty() ? run_dir + "/report" : out_dir).c_str());
  return 0;
}

}  // namespace photomodel::cli
