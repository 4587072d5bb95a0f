// Multiplicity correction across cells and metrics (docs/statistics.md: why Holm).
#pragma once

#include <vector>

namespace photomodel {

// Holm's step-down adjusted p-values, in the input order: the k-th smallest of m p-values is
// multiplied by m - k + 1, made monotone, capped at 1. NaN entries (no test made) stay NaN and do
// not count towards m.
std::vector<double> HolmAdjust(const std::vector<double>& p_values);

}  // namespace photomodel
