// Descriptive statistics and the significance tests reports use (two-sided p-values).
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

double NormalCdf(double z);
// Regularized incomplete beta I_x(a, b).
double RegularizedIncompleteBeta(double a, double b, double x);
double StudentTCdf(double t, double df);

struct TestResult {
  double statistic = 0;  // t, z or U
  double df = 0;         // Welch's degrees of freedom (t tests only)
  double p_value = 1;    // two-sided; 1 when the test cannot be made (too few samples)
  bool valid = false;
};

// Welch's unequal-variance t test of mean(b) - mean(a); statistic > 0 when b is larger.
TestResult WelchTTest(const std::vector<double>& a, const std::vector<double>& b);
// Mann-Whitney U with the normal approximation and tie correction; statistic is z, > 0 when b
// tends to be larger.
TestResult MannWhitneyTest(const std::vector<double>& a, const std::vector<double>& b);
// Pooled two-proportion z test of p_b - p_a (k successes of n).
TestResult TwoProportionZTest(size_t k_a, size_t n_a, size_t k_b, size_t n_b);
// Spearman's rank correlation (average ranks for ties); NaN when n < 2 or a side is constant.
double SpearmanRho(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace photomodel
