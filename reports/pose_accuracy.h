// Section "Pose accuracy" (what the paper does not report): translation and rotation errors with
// the BOP toolkit's definitions, te = ||t_est - t_gt||_2 (mm) and
// re = arccos((tr(R_est R_gt^T) - 1) / 2) (deg), plus in-plane, depth and tilt errors; recall
// over thresholds as tables and curves; ADD, MSSD and MSPD on the run's photo-models
// (reports/model_pose_accuracy.h) when the run directory has them.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

// te and re of a trial: the record's values, else computed from best_pose and ground_truth (re
// against the nearest of the truth's declared symmetric turns, as the runner computes it).
std::optional<double> TranslationError(const TrialRecord& trial);
std::optional<double> RotationError(const TrialRecord& trial);

// Fraction of `errors` <= each threshold.
std::vector<double> RecallCurve(const std::vector<double>& errors,
                                const std::vector<double>& thresholds);

// An error of a trial, when it has one.
using TrialValue = std::function<std::optional<double>(const TrialRecord&)>;
std::vector<double> CollectErrors(const std::vector<const TrialRecord*>& trials,
                                  const TrialValue& get);

// The rows of the pose tables: per setting all trials ("all", "all"), then per light and lux.
struct TrialGroup {
  std::string setting, light, lux;
  std::vector<const TrialRecord*> trials;
};
std::vector<TrialGroup> PoseGroups(const std::vector<TrialRecord>& all);

// Recall of `get` over 101 thresholds from 0 to `max_threshold`: a thick curve per setting, thin
// ones per light and lux.
Figure RecallFigure(const std::string& id, const std::string& title, const std::string& unit,
                    const std::vector<TrialGroup>& groups, const TrialValue& get,
                    double max_threshold);

Section BuildPoseAccuracySection(const ReportContext& context);

}  // namespace photomodel
