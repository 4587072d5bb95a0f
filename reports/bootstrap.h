// Seeded percentile-bootstrap confidence intervals (docs/statistics.md): the same data and seed
// give the same interval on every machine (photomodel::Rng, not <random>).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/rng.h"

namespace photomodel {

constexpr int kBootstrapResamples = 2000;
constexpr double kIntervalLevel = 0.95;

struct Interval {
  double estimate;  // the statistic of the data themselves
  double low;       // NaN when there are no data
  double high;
};

// Percentile bootstrap: `resamples` draws of n indices with replacement; the statistic of each
// draw (it receives the drawn indices into the caller's data); the interval is the
// (1 - level) / 2 and (1 + level) / 2 order statistics (nearest rank) of the draws, so infinite
// statistics (aRT without a success) are kept, not averaged.
Interval BootstrapInterval(size_t n, const std::function<double(const std::vector<size_t>&)>& statistic,
                           uint64_t seed, int resamples = kBootstrapResamples,
                           double level = kIntervalLevel);

// The mean of `values`, by the bootstrap above.
Interval MeanInterval(const std::vector<double>& values, uint64_t seed);
Interval MedianInterval(const std::vector<double>& values, uint64_t seed);

// Clustered data (trials nested in frames): resamples whole clusters, so the interval reflects
// the spread between clusters, not only within them. statistic receives the pooled values.
Interval ClusterMeanInterval(const std::vector<std::vector<double>>& clusters, uint64_t seed);

// The percentile interval (nearest rank) of bootstrap draws around `estimate`; sorts `draws`.
Interval PercentileInterval(double estimate, std::vector<double>& draws,
                            double level = kIntervalLevel);

// Two-level (nested) bootstrap for trials nested in frames (docs/statistics.md): each draw takes
// as many frames as a group has, with replacement, then within each drawn frame as many of its
// trials, with replacement, and `statistic` receives the drawn groups (group, frame, trial). With
// one frame per group this is the trials' (GA-seed) spread alone; with frames that differ it is
// dominated by the spread between frames, as it should be. Every group needs a frame and every
// frame a trial. `T` is the trial's value: a fitness, a recognised position (C5).
template <class T>
using Nested = std::vector<std::vector<std::vector<T>>>;  // group, frame, trial

// The draws themselves: `visit` receives each of `resamples` drawn sets of groups in turn (for
// several statistics of one draw, such as a list of targets).
template <class T>
void TwoLevelDraws(const Nested<T>& groups, const std::function<void(const Nested<T>&)>& visit,
                   uint64_t seed, int resamples = kBootstrapResamples) {
  Rng rng(seed);
  Nested<T> drawn(groups.size());
  for (int b = 0; b < resamples; ++b) {
    for (size_t g = 0; g < groups.size(); ++g) {
      const auto& frames = groups[g];
      drawn[g].resize(frames.size());
      for (auto& slot : drawn[g]) {
        const auto& frame = frames[static_cast<size_t>(rng.Below(frames.size()))];
        slot.resize(frame.size());
        for (auto& trial : slot) trial = frame[static_cast<size_t>(rng.Below(frame.size()))];
      }
    }
    visit(drawn);
  }
}

template <class T>
Interval TwoLevelBootstrap(const Nested<T>& groups,
                           const std::function<double(const Nested<T>&)>& statistic, uint64_t seed,
                           int resamples = kBootstrapResamples, double level = kIntervalLevel) {
  std::vector<double> draws;
  draws.reserve(static_cast<size_t>(resamples));
  TwoLevelDraws<T>(
      groups,
      [&](const Nested<T>& drawn) {
        const double value = statistic(drawn);
        if (value == value) draws.push_back(value);  // NaN draws are left out
      },
      seed, resamples);
  return PercentileInterval(statistic(groups), draws, level);
}

// The two-level bootstrap of a statistic of the groups' means of frame means (C3/C4: Spearman's
// rho over lux of the cells' means). NaN when a group or one of its frames is empty.
using FrameGroups = Nested<double>;
Interval TwoLevelInterval(const FrameGroups& groups,
                          const std::function<double(const std::vector<double>&)>& statistic,
                          uint64_t seed, int resamples = kBootstrapResamples,
                          double level = kIntervalLevel);
// The mean of one group's trials nested in frames, by the two-level bootstrap.
Interval TwoLevelMeanInterval(const std::vector<std::vector<double>>& frames, uint64_t seed);

// "0.637 [0.581, 0.690]"; "-" without data.
std::string FormatInterval(const Interval& interval, int digits = 3);

}  // namespace photomodel
