// `photomodel report --compare RUN_A RUN_B`: a CI gate of candidate run B against baseline A.
// It decides on the deterministic results (success, fitness, evaluations) with paired tests over
// the trials both runs share (same pairing key: same frame, same seed), overall and per cell
// (cloth x light x lux x setting), Holm-corrected; time only on request (--gate-time). The
// comparability table (run_comparability.h) opens it. Methods: docs/statistics.md.
#pragma once

#include <string>
#include <vector>

#include "reports/bootstrap.h"
#include "reports/run_comparability.h"
#include "reports/run_reader.h"
#include "reports/statistics.h"

namespace photomodel {

// A change is a regression when it is significant (Holm-adjusted p < alpha) AND worse than the
// tolerance, the smallest change that matters.
struct ComparisonTolerances {
  double success_rate = 0.02;  // absolute drop of the success rate (0..1)
  double fitness = 0.01;       // absolute drop of the mean fitness
  double evaluations = 0.10;   // relative increase of the mean evaluations per trial
  double time = 0.25;  // --gate-time: noise margin, relative increase of CPU seconds per evaluation
  double alpha = 0.05;  // family-wise significance level (per family: overall, cells)

  // "success=0.02,fitness=0.01,evaluations=0.1,time=0.5,alpha=0.01" (any subset); throws
  // InputError naming `where`.
  void Parse(const std::string& text, const std::string& where);
  void Validate(const std::string& where) const;
};

struct ComparisonOptions {
  ComparisonTolerances tolerances;
  bool gate_time = false;        // gate CPU seconds per evaluation too
  bool allow_different = false;  // compare runs that are not comparable (with a warning)
};

struct MetricComparison {
  std::string scope;   // "all" or "No.3 led 400 lx default"
  std::string metric;  // "success rate", "fitness", "evaluations", "CPU s / evaluation", ...
  bool paired = true;
  size_t n_a = 0, n_b = 0;
  size_t pairs = 0;        // paired: trials both runs have
  size_t informative = 0;  // paired: pairs that differ (discordant, non-zero difference)
  double a = 0, b = 0;     // the two runs' values (rates or means) over the compared trials
  // B against A with its 95% bootstrap interval: B - A for success and fitness, B / A - 1 for
  // evaluations and time.
  Interval effect{0, 0, 0};
  std::string test;  // "exact McNemar", "Wilcoxon signed-rank", ... ("unpaired" when unpaired)
  TestResult result;
  double adjusted_p = 1;  // Holm within its family
  bool gated = true;      // false: listed only (time without --gate-time)
  bool regression = false;
  std::string verdict;  // "identical", "better", "worse (within tolerance)", "regression",
                        // "no significant change", "too few samples to decide"
};

struct RunComparison {
  std::string run_a, run_b;
  std::string success_definition;  // "correct pose" or "recognized (fitness >= threshold)"
  ComparisonOptions options;
  Comparability comparability;
  std::vector<MetricComparison> overall;  // one Holm family
  std::vector<MetricComparison> cells;    // another Holm family
  bool regression = false;
};

RunComparison CompareRuns(const RunData& a, const RunData& b, const ComparisonOptions& options);
// Compact Markdown fit for a CI job summary: the comparability table first.
std::string ComparisonMarkdown(const RunComparison& comparison);

}  // namespace photomodel
