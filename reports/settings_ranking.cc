#include "reports/settings_ranking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "engine/rng.h"
#include "reports/multiple_testing.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

constexpr uint64_t kRankingSeed = 0x72616e6b696e67ull;  // fixed: the same run, the same groups
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Outcome {
  double evaluations = 0;
  double success = 0;  // 0 or 1
};

double Evaluations(const TrialRecord& t) {
  if (t.evaluations > 0) return static_cast<double>(t.evaluations);
  return t.history.empty() ? 0 : static_cast<double>(t.history.back().evaluations);
}

double Art(double evaluations, double successes) {
  return successes > 0 ? evaluations / successes : kInf;
}

// Paired bootstrap of log(aRT_b / aRT_a) over shared keys: two-sided p = twice the smaller
// fraction of draws on either side of 0 (ties split), at least 1 / resamples.
double PairedArtP(const std::vector<Outcome>& a, const std::vector<Outcome>& b, uint64_t seed) {
  const size_t n = a.size();
  if (n == 0) return 1;
  Rng rng(seed);
  double below = 0, above = 0;
  for (int r = 0; r < kBootstrapResamples; ++r) {
    double ea = 0, sa = 0, eb = 0, sb = 0;
    for (size_t k = 0; k < n; ++k) {
      const size_t i = static_cast<size_t>(rng.Below(n));
      ea += a[i].evaluations;
      sa += a[i].success;
      eb += b[i].evaluations;
      sb += b[i].success;
    }
    const double art_a = Art(ea, sa), art_b = Art(eb, sb);
    if (art_a == art_b) {
      below += 0.5;
      above += 0.5;
    } else if (art_b < art_a) {
      below += 1;
    } else {
      above += 1;
    }
  }
  const double p = 2 * std::min(below, above) / kBootstrapResamples;
  return std::clamp(p, 1.0 / kBootstrapResamples, 1.0);
}

}  // namespace

SettingsRanking RankSettings(const std::vector<TrialRecord>& trials, double alpha) {
  SettingsRanking ranking;
  const bool use_correct =
      !trials.empty() && std::all_of(trials.begin(), trials.end(),
                                     [](const TrialRecord& t) { return t.correct.has_value(); });
  ranking.success_definition = use_correct ? "correct pose" : "recognized";
  const auto success = [&](const TrialRecord& t) {
    return (use_correct ? t.correct.value_or(false) : t.recognized) ? 1.0 : 0.0;
  };
  std::map<std::string, std::map<std::string, Outcome>> by_setting;  // setting -> key -> outcome
  std::vector<RankedSetting> ranked, unranked;
  for (const auto& setting : Settings(trials)) {
    const auto selected = Select(trials, [&](const TrialRecord& t) { return t.setting == setting; });
    std::vector<Outcome> outcomes;
    for (const auto* t : selected) {
      outcomes.push_back({Evaluations(*t), success(*t)});
      by_setting[setting][t->pair_key] = outcomes.back();
    }
    RankedSetting row;
    row.setting = setting;
    row.trials = outcomes.size();
    const uint64_t seed = DeriveSeed(kRankingSeed, setting);
    row.success = BootstrapInterval(
        outcomes.size(),
        [&](const std::vector<size_t>& index) {
          double k = 0;
          for (size_t i : index) k += outcomes[i].success;
          return k / static_cast<double>(index.size());
        },
        seed);
    row.successes = static_cast<size_t>(std::lround(row.success.estimate * double(row.trials)));
    double evaluations = 0;
    for (const auto& o : outcomes) evaluations += o.evaluations;
    if (evaluations <= 0) {
      row.art = {NAN, NAN, NAN};
      unranked.push_back(row);
      continue;
    }
    row.art = BootstrapInterval(
        outcomes.size(),
        [&](const std::vector<size_t>& index) {
          double e = 0, k = 0;
          for (size_t i : index) {
            e += outcomes[i].evaluations;
            k += outcomes[i].success;
          }
          return Art(e, k);
        },
        seed + 1);
    ranked.push_back(row);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const RankedSetting& a, const RankedSetting& b) {
    return a.art.estimate < b.art.estimate;
  });
  // The keys every ranked setting has: the pairs of every comparison.
  std::vector<std::string> keys;
  if (!ranked.empty())
    for (const auto& [key, outcome] : by_setting[ranked.front().setting]) {
      bool everywhere = true;
      for (const auto& r : ranked) everywhere = everywhere && by_setting[r.setting].count(key);
      if (everywhere) keys.push_back(key);
    }
  ranking.paired_keys = keys.size();
  const auto outcomes_of = [&](const std::string& setting) {
    std::vector<Outcome> v;
    for (const auto& k : keys) v.push_back(by_setting[setting][k]);
    return v;
  };
  // All pairwise p-values (i < j in rank order), Holm-adjusted together.
  std::vector<std::pair<size_t, size_t>> pairs;
  std::vector<double> p;
  for (size_t i = 0; i < ranked.size(); ++i)
    for (size_t j = i + 1; j < ranked.size(); ++j) {
      pairs.emplace_back(i, j);
      p.push_back(PairedArtP(outcomes_of(ranked[i].setting), outcomes_of(ranked[j].setting),
                             DeriveSeed(kRankingSeed, ranked[i].setting + "|" + ranked[j].setting)));
    }
  const std::vector<double> adjusted = HolmAdjust(p);
  const auto adjusted_p = [&](size_t i, size_t j) {
    for (size_t k = 0; k < pairs.size(); ++k)
      if (pairs[k] == std::make_pair(i, j)) return adjusted[k];
    return 1.0;
  };
  size_t leader = 0;
  int group = 0;
  for (size_t i = 0; i < ranked.size(); ++i) {
    ranked[i].rank = static_cast<int>(i + 1);
    const double q = i == leader ? 1.0 : adjusted_p(leader, i);
    if (i == 0 || q < alpha) {
      leader = i;
      ++group;
      ranked[i].p_vs_leader = 1;
    } else {
      ranked[i].p_vs_leader = q;
    }
    ranked[i].group = group;
  }
  ranking.groups = group;
  ranking.rows = ranked;
  ranking.rows.insert(ranking.rows.end(), unranked.begin(), unranked.end());
  return ranking;
}

}  // namespace photomodel
