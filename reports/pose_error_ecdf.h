// The ECDF of pose errors per method: for translation error te (mm) and rotation error re (deg),
// the fraction of a method's trials with a ground truth whose error is at most x, on a log x axis
// (errors span from sub-millimetre to the size of the search window). The errors are the
// symmetry-aware ones of the pose-accuracy section (against the declared turn of the truth
// nearest the estimate); a trial that gave no pose counts as never within any x, so a curve ends
// below 1 by the share of such trials.
#pragma once

#include <vector>

#include "reports/pose_accuracy.h"
#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

// The errors of `trials` that have a ground truth, sorted; `trials_with_truth` counts those
// without an estimate too (they never reach a threshold).
struct ErrorEcdf {
  std::vector<double> errors;
  size_t trials_with_truth = 0;
};
ErrorEcdf MakeErrorEcdf(const std::vector<const TrialRecord*>& trials, const TrialValue& error);
// Fraction of trials_with_truth with error <= x; NaN without trials.
double ErrorEcdfAt(const ErrorEcdf& ecdf, double x);

// The two-panel figure `pose_error_ecdf` and its CSV, appended to `section`.
void AddPoseErrorEcdf(const ReportContext& context, Section& section);

}  // namespace photomodel
