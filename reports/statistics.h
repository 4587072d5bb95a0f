// Descriptive statistics, the distributions (Boost.Math) and the unpaired significance tests
// reports use (two-sided p-values). Paired tests: paired_tests.h; intervals: bootstrap.h;
// multiplicity: multiple_testing.h; why each was chosen: docs/statistics.md.
#pragma once

#include <cstddef>
#include <vector>

namespace photomodel {

double Mean(const std::vector<double>& v);         // NaN when empty
double SampleSd(const std::vector<double>& v);     // n - 1 denominator; NaN when n < 2
double Quantile(std::vector<double> v, double q);  // linear interpolation; NaN when empty
double Median(const std::vector<double>& v);
double Max(const std::vector<double>& v);  // NaN when empty
double Min(const std::vector<double>& v);  // NaN when empty
// 1-based ranks, ties sharing their average rank.
std::vector<double> AverageRanks(const std::vector<double>& v);

// Boost.Math's normal and Student t distributions.
double NormalCdf(double z);
double StudentTCdf(double t, double df);  // df > 0
// P(X <= k) for X ~ Binomial(n, p), Boost.Math.
double BinomialCdf(size_t k, size_t n, double p);

struct TestResult {
  double statistic = 0;  // t, z or U
  double df = 0;         // Welch's degrees of freedom (t tests only)
  double p_value = 1;    // two-sided; 1 when the test cannot be made (too few samples)
  bool valid = false;
  bool exact = false;    // the p-value is from the exact null distribution, not an approximation
};

// Unpaired tests: for samples that share no pairing key (reports label them "unpaired").
// Welch's unequal-variance t test of mean(b) - mean(a); statistic > 0 when b is larger.
TestResult WelchTTest(const std::vector<double>& a, const std::vector<double>& b);
// Mann-Whitney U with the normal approximation and tie correction; statistic is z, > 0 when b
// tends to be larger.
TestResult MannWhitneyTest(const std::vector<double>& a, const std::vector<double>& b);
// Pooled two-proportion z test of p_b - p_a (k successes of n).
TestResult TwoProportionZTest(size_t k_a, size_t n_a, size_t k_b, size_t n_b);
// Pearson's correlation coefficient; NaN when n < 2 or a side is constant.
double PearsonR(const std::vector<double>& x, const std::vector<double>& y);
// Spearman's rank correlation (average ranks for ties); NaN when n < 2 or a side is constant.
double SpearmanRho(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace photomodel
