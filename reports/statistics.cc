#include "reports/statistics.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>

namespace photomodel {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

std::vector<double> AverageRanks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
  std::vector<double> ranks(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
    i = j + 1;
  }
  return ranks;
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return kNan;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double SampleSd(const std::vector<double>& v) {
  if (v.size() < 2) return kNan;
  const double m = Mean(v);
  double sum = 0;
  for (double x : v) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNan;
  std::sort(v.begin(), v.end());
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, v.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return v[below] + fraction * (v[above] - v[below]);
}

double Median(const std::vector<double>& v) { return Quantile(v, 0.5); }
double Max(const std::vector<double>& v) {
  return v.empty() ? kNan : *std::max_element(v.begin(), v.end());
}
double Min(const std::vector<double>& v) {
  return v.empty() ? kNan : *std::min_element(v.begin(), v.end());
}

double NormalCdf(double z) {
  return boost::math::cdf(boost::math::normal_distribution<double>(0.0, 1.0), z);
}

double StudentTCdf(double t, double df) {
  return boost::math::cdf(boost::math::students_t_distribution<double>(df), t);
}

double BinomialCdf(size_t k, size_t n, double p) {
  if (k >= n) return 1.0;
  return boost::math::cdf(
      boost::math::binomial_distribution<double>(static_cast<double>(n), p), static_cast<double>(k));
}

TestResult WelchTTest(const std::vector<double>& a, const std::vector<double>& b) {
  TestResult r;
  if (a.size() < 2 || b.size() < 2) return r;
  const double va = std::pow(SampleSd(a), 2) / static_cast<double>(a.size());
  const double vb = std::pow(SampleSd(b), 2) / static_cast<double>(b.size());
  const double diff = Mean(b) - Mean(a);
  if (va + vb <= 0) {  // both constant: identical or infinitely significant
    r.valid = true;
    r.statistic = diff == 0 ? 0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
    r.p_value = diff == 0 ? 1 : 0;
    r.df = static_cast<double>(a.size() + b.size() - 2);
    return r;
  }
  r.statistic = diff / std::sqrt(va + vb);
  r.df = std::pow(va + vb, 2) / (va * va / static_cast<double>(a.size() - 1) +
                                 vb * vb / static_cast<double>(b.size() - 1));
  r.p_value = 2.0 * (1.0 - StudentTCdf(std::abs(r.statistic), r.df));
  r.valid = true;
  return r;
}

TestResult MannWhitneyTest(const std::vector<double>& a, const std::vector<double>& b) {
  TestResult r;
  if (a.empty() || b.empty()) return r;
  std::vector<double> all(a);
  all.insert(all.end(), b.begin(), b.end());
  const std::vector<double> ranks = AverageRanks(all);
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  double rank_sum_b = 0;
  for (size_t i = a.size(); i < all.size(); ++i) rank_sum_b += ranks[i];
  const double u_b = rank_sum_b - nb * (nb + 1) / 2;
  // Tie correction of the variance.
  std::vector<double> sorted(all);
  std::sort(sorted.begin(), sorted.end());
  double tie_sum = 0;
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const double t = static_cast<double>(j - i);
    tie_sum += t * t * t - t;
    i = j;
  }
  const double n = na + nb;
  const double variance = na * nb / 12.0 * ((n + 1) - tie_sum / (n * (n - 1)));
  r.valid = true;
  if (variance <= 0) {
    r.statistic = 0;
    r.p_value = 1;
    return r;
  }
  r.statistic = (u_b - na * nb / 2) / std::sqrt(variance);
  r.p_value = 2.0 * (1.0 - NormalCdf(std::abs(r.statistic)));
  return r;
}

TestResult TwoProportionZTest(size_t k_a, size_t n_a, size_t k_b, size_t n_b) {
  TestResult r;
  if (n_a == 0 || n_b == 0) return r;
  const double pa = static_cast<double>(k_a) / static_cast<double>(n_a);
  const double pb = static_cast<double>(k_b) / static_cast<double>(n_b);
  const double pooled = static_cast<double>(k_a + k_b) / static_cast<double>(n_a + n_b);
  const double se = std::sqrt(pooled * (1 - pooled) *
                              (1.0 / static_cast<double>(n_a) + 1.0 / static_cast<double>(n_b)));
  r.valid = true;
  if (se <= 0) {
    r.statistic = 0;
    r.p_value = 1;
    return r;
  }
  r.statistic = (pb - pa) / se;
  r.p_value = 2.0 * (1.0 - NormalCdf(std::abs(r.statistic)));
  return r;
}

double PearsonR(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return kNan;
  const double mx = Mean(x), my = Mean(y);
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0 || syy <= 0) return kNan;
  return sxy / std::sqrt(sxx * syy);
}

double SpearmanRho(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return kNan;
  return PearsonR(AverageRanks(x), AverageRanks(y));
}

}  // namespace photomodel
