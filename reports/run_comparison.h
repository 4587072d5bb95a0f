// `photomodel report --compare RUN_A RUN_B`: success rate, fitness and time of a candidate run B
// against a baseline run A, with significance tests, for CI.
#pragma once

#include <string>
#include <vector>

#include "reports/run_reader.h"
#include "reports/statistics.h"

namespace photomodel {

// A difference is a regression when it is worse than the tolerance AND significant (p < alpha).
struct ComparisonTolerances {
  double success_rate = 0.05;  // absolute drop of the success rate (0..1)
  double fitness = 0.05;       // absolute drop of the mean fitness
  double time = 0.25;          // relative increase of the mean wall time per trial
  double alpha = 0.05;         // significance level of the two-sided tests

  // "success=0.02,fitness=0.1,time=0.5,alpha=0.01" (any subset); throws InputError naming `where`.
  void Parse(const std::string& text, const std::string& where);
  void Validate(const std::string& where) const;
};

struct MetricComparison {
  std::string scope;   // "all" or "setting <name>"
  std::string metric;  // "success rate", "fitness", "wall seconds"
  size_t n_a = 0, n_b = 0;
  double a = 0, b = 0;  // the two runs' values (rates or means)
  std::string test;     // "two-proportion z", "Welch t", "Mann-Whitney U"
  TestResult result;
  bool regression = false;
  std::string verdict;  // "better", "worse", "no significant change", "regression"
};

struct RunComparison {
  std::string run_a, run_b;
  std::string success_definition;  // "correct pose" or "recognized (fitness >= threshold)"
  ComparisonTolerances tolerances;
  std::vector<MetricComparison> metrics;
  bool regression = false;
};

RunComparison CompareRuns(const RunData& a, const RunData& b, const ComparisonTolerances& tol);
// Compact Markdown fit for a CI job summary.
std::string ComparisonMarkdown(const RunComparison& comparison);

}  // namespace photomodel
