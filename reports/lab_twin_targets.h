// The lab twin against the paper: issue 15's "done when" targets on a run's cells, beside the same
// numbers on the paper's Tables 1-2 (docs/lab_fit.md "The targets"). The levels, the lamp
// difference, the lux trends and the within-cloth variation are read from the cell means over
// trials (the expected value of one GA run, which is what a cell of the paper holds); C1 from the
// best of a cell's trials, as the claims section does.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "reports/bootstrap.h"
#include "reports/fitness_cells.h"
#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

// One light source's pattern over a grid: the mean over its cells, the RMS of each cell about
// its cloth's mean over lux (the within-cloth variation over lux), and the mean over cloths of
// Spearman's rho of F with lux (cloths with fewer than 2 lux levels or constant F left out).
struct LightPattern {
  size_t cells = 0, cloths = 0;  // cloths: those in the mean rho
  double mean = NAN, min = NAN;
  double within_cloth_rms = NAN;
  double mean_spearman = NAN;
};
LightPattern PatternOf(const FitnessGrid& grid, const std::string& light_source);

// The paired lamp difference: fluorescent - LED over the cloth x lux cells under both, its mean
// and Wilcoxon signed-rank p (two-sided; reports/paired_tests.h).
struct LampDifference {
  size_t cells = 0;
  double mean = NAN, p_value = NAN;
};
LampDifference FluorescentMinusLed(const FitnessGrid& grid);

struct LabTwinTarget {
  std::string name;    // "mean F, fluorescent"
  std::string target;  // "0.714-1.014 (the paper's 0.864 +- 0.15)"
  std::string paper;   // the same number on the paper's tables
  std::string value;   // on the run
  double number = NAN;  // the run's value, for the CSV
  bool met = false;
  int digits = 3;       // of `number` on the page (0 for a count)
};

// The targets of issue 15 on a run's cell means and bests against the paper's grid, on the cells
// both have. `threshold` for C1. Empty when either light source is missing from the cells.
std::vector<LabTwinTarget> EvaluateLabTwinTargets(const FitnessGrid& means, const FitnessGrid& best,
                                                  const FitnessGrid& paper, double threshold);

// How sure each target's verdict is, over the run's own frames: a two-level bootstrap (each cell's
// frames drawn with replacement, then each drawn frame's trials; reports/bootstrap.h) with every
// target evaluated on every draw, in the order EvaluateLabTwinTargets gives them. The model photos
// are one draw per cloth and stay fixed, so a run with another simulator seed can move a target
// further than this (docs/lab_fit.md, "How sure the targets are"). Empty as EvaluateLabTwinTargets.
struct TargetSpread {
  Interval value;          // of LabTwinTarget::number
  double share_met = NAN;  // the share of the draws that meet the target
};
std::vector<TargetSpread> LabTwinTargetSpread(const std::vector<const TrialRecord*>& trials,
                                              const FitnessGrid& paper, double threshold,
                                              uint64_t seed, int resamples = 1000);

Section BuildLabTwinSection(const ReportContext& context);

}  // namespace photomodel
