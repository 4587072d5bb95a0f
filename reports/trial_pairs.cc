#include "reports/trial_pairs.h"

#include <set>
#include <string>
#include <unordered_map>

namespace photomodel {
namespace {

bool SingleSetting(const std::vector<const TrialRecord*>& trials) {
  std::set<std::string> settings;
  for (const auto* t : trials) settings.insert(t->setting);
  return settings.size() <= 1;
}

}  // namespace

std::vector<TrialPair> PairTrials(const std::vector<const TrialRecord*>& a,
                                  const std::vector<const TrialRecord*>& b) {
  const bool ignore_setting = SingleSetting(a) && SingleSetting(b);
  const auto key = [&](const TrialRecord& t) {
    return ignore_setting ? t.pair_key : t.setting + '\n' + t.pair_key;
  };
  std::unordered_map<std::string, const TrialRecord*> by_key;
  for (const auto* t : b) by_key.emplace(key(*t), t);
  std::vector<TrialPair> pairs;
  for (const auto* t : a) {
    const auto it = by_key.find(key(*t));
    if (it != by_key.end()) pairs.push_back({t, it->second});
  }
  return pairs;
}

}  // namespace photomodel
