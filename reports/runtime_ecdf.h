// The runtime ECDF in the manner of COCO's post-processing (N. Hansen et al., "COCO: a platform
// for comparing continuous optimizers in a black-box setting", Optimization Methods and Software
// 36, 2021; its aggregated "empirical runtime distributions"): per problem a set of fitness
// targets, per method one curve, the fraction of (trial, target) pairs whose target the trial's
// best fitness reached within a budget of evaluations, on a log evaluations axis, aggregated over
// all problems. A problem is one frame (cloth x light x lux x repeat); its targets are
// q x F_ref, q = 0.50, 0.55, ..., 0.95, 0.99, relative to the problem's own F_ref, so a problem
// whose fitness is low everywhere (No.11 under LED) counts as much as an easy one.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

// The fractions q of F_ref that make a problem's targets.
const std::vector<double>& RelativeTargets();

struct EcdfProblem {
  std::string key;  // "No.3/fluorescent/700lx/r0"
  std::string cloth, light_source;
  double lux = 0;
  int repeat = 0;
  double f_at_truth = NAN;  // F at the true pose: from the trial records, else a scan of this frame
  double best_found = NAN;  // the best final F of any trial (any setting) on the frame
  // F at the truth where the run has it, else the best found (COCO's "best known" reference).
  double reference = NAN;
  bool reference_is_truth = false;
  size_t trials = 0;
};

// The problems of a run, in trial-file order of first appearance. F at the truth comes from a
// distribution file of the same frame whose base pose is the ground truth (`fitness_at_base`).
std::vector<EcdfProblem> EcdfProblems(const RunData& run);

// The key of a trial's problem.
std::string ProblemKey(const TrialRecord& trial);

// One curve: the runtimes (evaluations) of the (trial, target) pairs that reached their target,
// and the number of pairs (trials x targets) it counts, reached or not.
struct RuntimeEcdf {
  std::string name;
  std::vector<double> runtimes;  // sorted
  size_t pairs = 0;
  size_t trials = 0;
  // The median of the trials' evaluation counts: beyond it fewer than half the trials still run,
  // so COCO marks it on the curve.
  double median_budget = NAN;
};
RuntimeEcdf MakeRuntimeEcdf(const std::string& name, const std::vector<const TrialRecord*>& trials,
                            const std::vector<EcdfProblem>& problems);
// Fraction of the curve's pairs reached within `budget` evaluations; NaN without pairs.
double EcdfAt(const RuntimeEcdf& curve, double budget);

// The figure `runtime_ecdf`, its summary table and its CSVs (the curves at every budget, the
// problems and their references), appended to `section`.
void AddRuntimeEcdf(const ReportContext& context, Section& section);

}  // namespace photomodel
