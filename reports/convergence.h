// Section "GA convergence and settings benchmark": best fitness against generations and
// evaluations (from the trials' `history`), and, in the way COCO compares optimizers, the
// average runtime to target (aRT, in evaluations) and a ranked table of settings.
#pragma once

#include <optional>
#include <vector>

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

// The trial's fitness evaluations: its record's count, else the last history entry's.
double TotalEvaluations(const TrialRecord& trial);
// Best fitness so far after `evaluations` (the last history entry with evaluations <= budget);
// NaN before the first entry.
double BestAtEvaluations(const TrialRecord& trial, double evaluations);
// Evaluations at which the trial's best fitness first reached `target`; nullopt if never.
std::optional<double> EvaluationsToTarget(const TrialRecord& trial, double target);
// COCO's aRT: (sum of evaluations to target of successful trials + sum of all evaluations of
// unsuccessful ones) / number of successes; NaN without success.
double AverageRuntime(const std::vector<const TrialRecord*>& trials, double target);

Section BuildConvergenceSection(const ReportContext& context);

}  // namespace photomodel
