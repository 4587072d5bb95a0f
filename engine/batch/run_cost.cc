#include "engine/batch/run_cost.h"

#include <algorithm>
#include <cstdio>

#include "engine/batch/trial_expansion.h"
#include "engine/error.h"

namespace photomodel {
namespace {

double NumberOr(const Json& j, const char* key, double fallback) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

template <typename T>
bool Chosen(const std::optional<std::vector<T>>& list, const T& value) {
  return !list || std::find(list->begin(), list->end(), value) != list->end();
}

std::string Figure(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), v < 1e6 ? "%.0f" : "%.3g", v);
  return buffer;
}

}  // namespace

double EvaluationsPerTrial(const Json& m) {
  const std::string kind = m.value("kind", std::string("ga"));
  if (kind == "features")
    return m.contains("refine") && m["refine"].is_object() ? EvaluationsPerTrial(m["refine"]) : 0;
  if (kind == "random") return NumberOr(m, "evaluations", -1);
  if (kind == "grid") return -1;
  const double population = NumberOr(m, "population", -1);
  const double generations = NumberOr(m, kind == "ga" ? "max_generations" : "generations", -1);
  if (population < 0 || generations < 0) return -1;
  double bound = population * (generations + 1);
  const double cap = NumberOr(m, "max_evaluations", 0);
  if (cap > 0) bound = std::min(bound, cap);
  return bound;
}

RunCost EstimateRunCost(const ExperimentSpec& spec, const std::vector<FrameKey>& keys) {
  RunCost cost;
  double frames = 0;
  for (const auto& k : keys)
    if (Chosen(spec.conditions.cloths, k.cloth_id) &&
        Chosen(spec.conditions.light_sources, k.condition.light_source) &&
        Chosen(spec.conditions.lux, k.condition.lux) && Chosen(spec.conditions.repeats, k.repeat))
      ++frames;
  for (const auto& point : ExpandSweep(spec)) {
    const double trials = frames * spec.trials;
    cost.trials += trials;
    const double per_trial = EvaluationsPerTrial(point.optimizer);
    if (per_trial < 0)
      cost.evaluations_known = false;
    else
      cost.trial_evaluations += trials * per_trial;
  }
  const DistributionSpec& d = spec.distributions;
  if (d.enabled) {
    std::vector<std::string> seen;  // one frame per (cloth, light, lux)
    for (const auto& k : keys) {
      if (!Chosen(d.conditions.cloths, k.cloth_id) ||
          !Chosen(d.conditions.light_sources, k.condition.light_source) ||
          !Chosen(d.conditions.lux, k.condition.lux))
        continue;
      const std::string id = k.cloth_id + "/" + k.condition.light_source + "/" + LuxName(k.condition.lux);
      if (std::find(seen.begin(), seen.end(), id) == seen.end()) seen.push_back(id);
    }
    cost.distribution_frames = static_cast<double>(seen.size());
    double per_frame = 0;
    if (d.xy) per_frame += static_cast<double>(d.x_offset_mm.Count()) * d.y_offset_mm.Count();
    per_frame += static_cast<double>(d.angle_axes.size()) * d.angle_deg.Count();
    cost.distribution_evaluations = cost.distribution_frames * per_frame;
  }
  return cost;
}

std::string DescribeRunCost(const RunCost& c) {
  std::string out = Figure(c.trials) + " trials";
  if (c.evaluations_known)
    out += ", at most " + Figure(c.trial_evaluations) + " fitness evaluations";
  else
    out += " (an optimizer without a fixed budget: evaluations not bounded in advance)";
  if (c.distribution_frames > 0)
    out += "; " + Figure(c.distribution_frames) + " distribution frames, " +
           Figure(c.distribution_evaluations) + " evaluations";
  char cpu[96];
  std::snprintf(cpu, sizeof(cpu), "; about %.3g s of CPU time (at %.2g us per evaluation)",
                c.CpuSeconds(), kSecondsPerEvaluation * 1e6);
  return out + cpu;
}

void RequirePlanWithinLimits(const RunCost& cost, const ExperimentSpec& spec) {
  if (cost.trials > kMaxPlannedTrials)
    throw InputError(spec.source, Figure(cost.trials) + " trials planned (frames x sweep points x "
                                  "trials), expected at most " + Figure(kMaxPlannedTrials));
}

void RequireWithinBudget(const RunCost& cost, const ExperimentSpec& spec, bool confirmed) {
  if (confirmed || cost.CpuSeconds() <= kCpuBudgetSeconds) return;
  char text[256];
  std::snprintf(text, sizeof(text),
                "the plan needs about %.3g CPU hours, above the budget of %.3g CPU hours "
                "(docs/run_directory.md, \"Limits on a plan\"); run with --yes to start it anyway",
                cost.CpuSeconds() / 3600, kCpuBudgetSeconds / 3600);
  throw InputError(spec.source, text);
}

}  // namespace photomodel
