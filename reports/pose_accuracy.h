// Section "Pose accuracy" (what the paper does not report): translation and rotation errors with
// the BOP toolkit's definitions, te = ||t_est - t_gt||_2 (mm) and
// re = arccos((tr(R_est R_gt^T) - 1) / 2) (deg), plus in-plane, depth and tilt errors; recall
// over thresholds as tables and curves. ADD/MSSD/MSPD need the model's 3D points (and MSPD the
// camera), which the run directory does not store: reported as not computable.
#pragma once

#include <optional>
#include <vector>

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

// te and re of a trial: the record's values, else computed from best_pose and ground_truth.
std::optional<double> TranslationError(const TrialRecord& trial);
std::optional<double> RotationError(const TrialRecord& trial);

// Fraction of `errors` <= each threshold.
std::vector<double> RecallCurve(const std::vector<double>& errors,
                                const std::vector<double>& thresholds);

Section BuildPoseAccuracySection(const ReportContext& context);

}  // namespace photomodel
