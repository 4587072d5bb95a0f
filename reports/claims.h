// The paper's claims C1-C6 (reports/data/paper_tables.json) evaluated on a run: a verdict and
// the numbers behind it. C1-C4 are also evaluated on the paper's own Tables 1 and 2.
#pragma once

#include <string>
#include <vector>

#include "reports/fitness_cells.h"
#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

enum class Verdict { kHolds, kDoesNotHold, kNotTestable };
std::string ToString(Verdict verdict);  // "holds", "does not hold", "not testable on this run"

struct ClaimResult {
  std::string id;    // "C1"
  std::string text;  // the claim as the paper states it
  Verdict verdict = Verdict::kNotTestable;
  std::string numbers;                            // the evidence
  Verdict paper_verdict = Verdict::kNotTestable;  // on the paper's own tables (C1-C4)
  std::string paper_numbers;
};

// C1: every cell's best fitness >= threshold.
ClaimResult EvaluateC1(const FitnessGrid& best, double threshold);
// C2: mean fitness under fluorescent > under LED over the cells present under both.
ClaimResult EvaluateC2(const FitnessGrid& grid);
// C3 / C4: fitness falls (C3, fluorescent) or rises (C4, LED) with lux for every cloth except
// the paper's exceptions (Spearman's rho over lux < 0 / > 0).
ClaimResult EvaluateTrend(const FitnessGrid& grid, const std::string& id, const std::string& light,
                          int sign, const std::vector<std::string>& exceptions);

std::vector<ClaimResult> EvaluateClaims(const ReportContext& context, const std::string& setting);
Section BuildClaimsSection(const ReportContext& context);

}  // namespace photomodel
