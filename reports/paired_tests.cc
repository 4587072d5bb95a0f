#include "reports/paired_tests.h"

#include <algorithm>
#include <cmath>

namespace photomodel {
namespace {

constexpr size_t kMaxExactWilcoxon = 60;

std::vector<double> NonZero(const std::vector<double>& differences) {
  std::vector<double> out;
  for (double d : differences)
    if (d != 0 && !std::isnan(d)) out.push_back(d);
  return out;
}

// Two-sided p of an exact Binomial(n, 1/2) count k.
double TwoSidedBinomialHalf(size_t k, size_t n) {
  const size_t low = std::min(k, n - k);
  return std::min(1.0, 2.0 * BinomialCdf(low, n, 0.5));
}

// Number of subsets of {1..n} per rank sum: the exact null distribution of W+ (times 2^n).
std::vector<double> SignedRankCounts(size_t n) {
  const size_t max_sum = n * (n + 1) / 2;
  std::vector<double> counts(max_sum + 1, 0.0);
  counts[0] = 1;
  for (size_t r = 1; r <= n; ++r)
    for (size_t s = max_sum; s >= r; --s) counts[s] += counts[s - r];
  return counts;
}

}  // namespace

TestResult ExactMcNemarTest(size_t only_a, size_t only_b) {
  TestResult r;
  r.valid = true;
  r.exact = true;
  r.statistic = static_cast<double>(only_b) - static_cast<double>(only_a);
  const size_t n = only_a + only_b;
  r.p_value = n == 0 ? 1.0 : TwoSidedBinomialHalf(only_b, n);
  return r;
}

TestResult SignTest(const std::vector<double>& differences) {
  const std::vector<double> d = NonZero(differences);
  const size_t positive = std::count_if(d.begin(), d.end(), [](double x) { return x > 0; });
  return ExactMcNemarTest(d.size() - positive, positive);
}

TestResult WilcoxonSignedRankTest(const std::vector<double>& differences) {
  TestResult r;
  const std::vector<double> d = NonZero(differences);
  r.valid = true;
  if (d.empty()) {
    r.exact = true;
    return r;  // p = 1: nothing differs
  }
  std::vector<double> magnitude;
  for (double x : d) magnitude.push_back(std::abs(x));
  const std::vector<double> ranks = AverageRanks(magnitude);
  double w_plus = 0;
  for (size_t i = 0; i < d.size(); ++i)
    if (d[i] > 0) w_plus += ranks[i];
  r.statistic = w_plus;
  const double n = static_cast<double>(d.size());
  const double mean = n * (n + 1) / 4;
  std::vector<double> sorted(magnitude);
  std::sort(sorted.begin(), sorted.end());
  double tie_term = 0;
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  if (tie_term == 0 && d.size() <= kMaxExactWilcoxon) {
    const std::vector<double> counts = SignedRankCounts(d.size());
    const double total = std::ldexp(1.0, static_cast<int>(d.size()));
    // Two-sided: twice the smaller tail (the distribution is symmetric about its mean).
    const size_t w = static_cast<size_t>(std::lround(w_plus));
    const size_t low = std::min(w, counts.size() - 1 - w);
    double tail = 0;
    for (size_t s = 0; s <= low; ++s) tail += counts[s];
    r.p_value = std::min(1.0, 2.0 * tail / total);
    r.exact = true;
    return r;
  }
  const double variance = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
  if (variance <= 0) return r;
  const double excess = std::max(0.0, std::abs(w_plus - mean) - 0.5);  // continuity correction
  r.p_value = std::min(1.0, 2.0 * (1.0 - NormalCdf(excess / std::sqrt(variance))));
  return r;
}

double SmallestAttainablePValue(size_t nonzero_pairs) {
  return std::min(1.0, std::ldexp(1.0, 1 - static_cast<int>(std::min<size_t>(nonzero_pairs, 1000))));
}

}  // namespace photomodel
