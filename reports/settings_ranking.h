// The settings benchmark's ranking (docs/statistics.md): each setting's success rate and aRT to
// success with bootstrap intervals, ranked by aRT, and groups of settings the data cannot tell
// apart, so two runs with other seeds agree on the groups instead of swapping close ranks.
#pragma once

#include <string>
#include <vector>

#include "engine/batch/trial_record.h"
#include "reports/bootstrap.h"

namespace photomodel {

struct RankedSetting {
  std::string setting;
  size_t trials = 0, successes = 0;
  Interval success{0, 0, 0};  // success rate, 95% bootstrap interval over trials
  Interval art{0, 0, 0};      // evaluations of all trials / successes (inf without a success)
  int rank = 0;               // 1-based by aRT; 0: unranked (spends no fitness evaluations)
  int group = 0;              // tied group, 1-based; 0 when unranked
  double p_vs_leader = 1;     // Holm-adjusted p against its group's leader (1 for the leader)
};

struct SettingsRanking {
  std::string success_definition;  // "correct pose" or "recognized"
  size_t paired_keys = 0;          // pair keys every ranked setting has
  std::vector<RankedSetting> rows;  // ranked first, in rank order, then the unranked
  int groups = 0;
};

// Settings are compared pairwise by a paired bootstrap of log(aRT ratio) over the pair keys they
// share (2000 resamples, seeded), p-values Holm-adjusted over all pairs; walking the ranking, a
// setting joins the current group while it is not significantly worse than the group's leader.
SettingsRanking RankSettings(const std::vector<TrialRecord>& trials, double alpha = 0.05);

}  // namespace photomodel
