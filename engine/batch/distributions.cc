#include "engine/batch/distributions.h"

#include <algorithm>

#include "engine/batch/trial_method.h"
#include "engine/optim/optimizer_factory.h"
#include "engine/pose_json.h"
#include "engine/rng.h"

namespace photomodel {

std::vector<std::string> DistributionTask::FileNames(const DistributionSpec& spec) const {
  std::vector<std::string> names;
  if (spec.xy) names.push_back(stem + "_xy.json");
  for (RotationAxis axis : spec.angle_axes)
    names.push_back(stem + "_angle_" + ToString(axis) + ".json");
  return names;
}

std::vector<DistributionTask> ExpandDistributions(const ExperimentSpec& spec,
                                                  const std::vector<FrameKey>& keys) {
  std::vector<DistributionTask> tasks;
  const DistributionSpec& d = spec.distributions;
  if (!d.enabled) return tasks;
  const ConditionSelection& c = d.conditions;
  for (const auto& cloth : *c.cloths)
    for (const auto& light : *c.light_sources)
      for (double lux : *c.lux)
        for (int repeat : *c.repeats) {
          FrameKey key{cloth, Condition{light, lux}, repeat};
          if (std::find(keys.begin(), keys.end(), key) == keys.end()) continue;
          DistributionTask task;
          task.index = static_cast<int>(tasks.size());
          task.frame = key;
          task.stem = cloth + "_" + light + "_" + LuxName(lux) + "lx";
          tasks.push_back(std::move(task));
          break;  // the first chosen repeat only
        }
  return tasks;
}

void ComputeDistribution(const ExperimentSpec& spec, const DistributionTask& task,
                         const FitnessEvaluator& fitness, const std::optional<Pose>& ground_truth,
                         const std::string& directory) {
  const Objective objective = [&](const Pose& p) { return fitness.F(p); };
  Pose base;
  std::string base_kind;
  if (ground_truth) {
    base = *ground_truth;
    base_kind = "ground_truth";
  } else {
    // The feature peer and the accurate pipeline are no Optimizer: their runs find the base with
    // the default GA.
    const Json settings = IsSearchOptimizer(spec.optimizer) ? spec.optimizer : Json{{"kind", "ga"}};
    auto optimizer = MakeOptimizer(JsonReader(settings, "resolved spec", "optimizer"));
    base = optimizer
               ->Maximize(objective, spec.search,
                          DeriveSeed(spec.seed, "distribution/" + task.frame.ToString()))
               .best_pose;
    base_kind = "best_found";
  }
  auto annotate = [&](Json j) {
    j["frame"] = task.frame.ToString();
    j["cloth"] = task.frame.cloth_id;
    j["light_source"] = task.frame.condition.light_source;
    j["lux"] = task.frame.condition.lux;
    j["base"] = base_kind;
    j["fitness_at_base"] = fitness.F(base);
    return j;
  };
  const DistributionSpec& d = spec.distributions;
  if (d.xy) {
    const Axis x{base.x_mm + d.x_offset_mm.start, base.x_mm + d.x_offset_mm.stop,
                 d.x_offset_mm.step};
    const Axis y{base.y_mm + d.y_offset_mm.start, base.y_mm + d.y_offset_mm.stop,
                 d.y_offset_mm.step};
    WriteJsonFile(directory + "/" + task.stem + "_xy.json",
                  annotate(XyScanToJson(ScanXy(objective, base, x, y))));
  }
  for (RotationAxis axis : d.angle_axes)
    WriteJsonFile(directory + "/" + task.stem + "_angle_" + ToString(axis) + ".json",
                  annotate(AngleScanToJson(ScanAngle(objective, base, axis, d.angle_deg))));
}

}  // namespace photomodel
