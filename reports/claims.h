// The paper's claims C1-C6 (reports/data/paper_tables.json) evaluated on a run: a verdict with
// the test and interval behind it (docs/statistics.md). C1-C4 are also evaluated on the paper's
// own Tables 1 and 2.
#pragma once

#include <string>
#include <vector>

#include "reports/fitness_cells.h"
#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

// supported: the data show the claim (a significant test in its direction, or an interval inside
// its bound); contradicted: they show the opposite; inconclusive: neither.
enum class Verdict { kSupported, kContradicted, kInconclusive, kNotTestable };
// "supported", "contradicted", "inconclusive", "not testable on this run"
std::string ToString(Verdict verdict);

// Per-trial fitness of each (light, cloth, lux) cell grouped by frame (repeat): trials nest in
// frames, so intervals resample frames, then trials within them (bootstrap.h TwoLevelInterval).
struct CellSamples {
  std::string light_source, cloth;
  double lux = 0;
  std::vector<std::vector<double>> frames;  // per frame, its trials' fitness
};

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
// C2: fitness under fluorescent > under LED, paired over the cloth x lux cells present under
// both: Wilcoxon signed-rank of the differences, their mean with a bootstrap interval over cells.
ClaimResult EvaluateC2(const FitnessGrid& grid);
// C3 / C4: fitness falls (C3, fluorescent) or rises (C4, LED) with lux, the paper's exceptions
// left out: Spearman's rho over lux per cloth (with a two-level bootstrap interval, frames then
// trials within frames, when `samples` has them), and a permutation test of the mean rho across cloths (lux order shuffled
// within each cloth), one-sided in the claimed direction.
ClaimResult EvaluateTrend(const FitnessGrid& grid, const std::string& id, const std::string& light,
                          int sign, const std::vector<std::string>& exceptions,
                          const std::vector<CellSamples>& samples = {});

// C1-C4 on one table of fitness values (the paper's Tables 1-2, or a simulated lab's prediction),
// with the paper's exceptions to C3 (No.2, No.6) and C4 (No.11); `threshold` for C1.
std::vector<ClaimResult> EvaluateTableClaims(const FitnessGrid& grid, double threshold);

std::vector<ClaimResult> EvaluateClaims(const ReportContext& context, const std::string& setting);
Section BuildClaimsSection(const ReportContext& context);

}  // namespace photomodel
