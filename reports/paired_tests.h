// Tests of paired samples (two runs or two settings over the same pairing keys, common random
// numbers): exact McNemar, sign test and Wilcoxon signed-rank, all two-sided. Why these:
// docs/statistics.md.
#pragma once

#include <cstddef>
#include <vector>

#include "reports/statistics.h"

namespace photomodel {

// Exact McNemar test of paired successes: `only_a` pairs where only A succeeded, `only_b` where
// only B did (concordant pairs carry no information). p = min(1, 2 P(X <= min)) with
// X ~ Binomial(only_a + only_b, 1/2); statistic = only_b - only_a.
TestResult ExactMcNemarTest(size_t only_a, size_t only_b);

// Sign test of differences (B - A): zeros dropped, exact binomial as McNemar's; statistic =
// positives - negatives.
TestResult SignTest(const std::vector<double>& differences);

// Wilcoxon signed-rank test of differences (B - A): zeros dropped (Wilcoxon's convention), ranks
// of |d| with ties averaged. Exact null distribution when there are no ties and at most 60
// non-zero differences, else the normal approximation with tie and continuity corrections.
// statistic = W+ (the sum of the ranks of the positive differences).
TestResult WilcoxonSignedRankTest(const std::vector<double>& differences);

// The smallest two-sided p-value the exact sign / McNemar / Wilcoxon tests can give with n
// non-zero differences: 2^(1 - n). Above alpha, no outcome could be significant: "too few samples
// to decide".
double SmallestAttainablePValue(size_t nonzero_pairs);

}  // namespace photomodel
