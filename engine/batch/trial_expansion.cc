#include "engine/batch/trial_expansion.h"

#include <algorithm>

#include "engine/error.h"
#include "engine/rng.h"

namespace photomodel {
namespace {

std::string ValueName(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

}  // namespace

std::vector<SweepPoint> ExpandSweep(const ExperimentSpec& spec) {
  if (!spec.optimizers.empty()) {
    std::vector<SweepPoint> points;
    for (const auto& n : spec.optimizers)
      points.push_back(SweepPoint{"optimizer=" + n.name, Json{{"optimizer", n.name}}, n.settings});
    return points;
  }
  if (spec.sweep.empty()) return {SweepPoint{"default", Json::object(), spec.optimizer}};
  size_t count = 1;
  for (const auto& a : spec.sweep) count *= a.values.size();
  std::vector<SweepPoint> points;
  points.reserve(count);
  for (size_t p = 0; p < count; ++p) {
    std::vector<size_t> index(spec.sweep.size());
    size_t rest = p;
    for (size_t a = spec.sweep.size(); a-- > 0;) {
      index[a] = rest % spec.sweep[a].values.size();
      rest /= spec.sweep[a].values.size();
    }
    SweepPoint point;
    point.name.clear();
    point.optimizer = spec.optimizer;
    for (size_t a = 0; a < spec.sweep.size(); ++a) {
      const Json& v = spec.sweep[a].values[index[a]];
      if (a) point.name += ",";
      point.name += spec.sweep[a].name + "=" + ValueName(v);
      point.values[spec.sweep[a].name] = v;
      point.optimizer[spec.sweep[a].name] = v;
    }
    points.push_back(std::move(point));
  }
  return points;
}

std::vector<TrialSpec> ExpandTrials(const ExperimentSpec& spec, const std::vector<FrameKey>& keys) {
  const ConditionSelection& c = spec.conditions;
  if (!c.cloths || !c.light_sources || !c.lux || !c.repeats)
    throw std::logic_error("ExpandTrials needs a spec after ResolveConditions");
  const std::vector<SweepPoint> points = ExpandSweep(spec);
  std::vector<TrialSpec> trials;
  for (const auto& cloth : *c.cloths)
    for (const auto& light : *c.light_sources)
      for (double lux : *c.lux)
        for (int repeat : *c.repeats) {
          FrameKey key{cloth, Condition{light, lux}, repeat};
          if (std::find(keys.begin(), keys.end(), key) == keys.end()) continue;
          const std::string frame_id =
              cloth + "/" + light + "/" + LuxName(lux) + "lx/r" + std::to_string(repeat);
          for (size_t p = 0; p < points.size(); ++p)
            for (int t = 0; t < spec.trials; ++t) {
              TrialSpec trial;
              trial.index = static_cast<int>(trials.size());
              trial.pair_key = frame_id + "/t" + std::to_string(t);
              trial.trial_id = trial.pair_key;
              if (!spec.sweep.empty() || !spec.optimizers.empty()) trial.trial_id += "/" + points[p].name;
              trial.frame = key;
              trial.trial = t;
              trial.sweep_point = static_cast<int>(p);
              // Not the setting's name: common random numbers across settings (and, without a
              // sweep, the seeds runs before pair keys existed had).
              trial.seed = DeriveSeed(spec.seed, trial.pair_key);
              trials.push_back(std::move(trial));
            }
        }
  return trials;
}

Shard ParseShard(const std::string& text, const std::string& where) {
  const size_t slash = text.find('/');
  auto bad = [&]() {
    throw InputError(where, "\"" + text + "\": expected K/N with 0 <= K < N (e.g. 0/4)");
  };
  if (slash == std::string::npos) bad();
  try {
    size_t used_k = 0, used_n = 0;
    const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
    Shard s{std::stoi(k, &used_k), std::stoi(n, &used_n)};
    if (used_k != k.size() || used_n != n.size() || s.count < 1 || s.index < 0 ||
        s.index >= s.count)
      bad();
    return s;
  } catch (const std::logic_error&) {
    bad();
  }
  return {};
}

}  // namespace photomodel
