#include "engine/optim/coarse_to_fine.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/error.h"

namespace photomodel {

void CoarseToFineOptions::Validate(const std::string& where) const {
  if (!(grid_step_mm > 0)) throw InputError(where + ".grid_step_mm", "expected value > 0");
  if (!(grid_step_deg > 0 && grid_step_deg <= 180))
    throw InputError(where + ".grid_step_deg", "expected 0 < value <= 180");
  if (!(min_step_fraction > 0 && min_step_fraction < 1))
    throw InputError(where + ".min_step_fraction", "expected 0 < value < 1");
}

CoarseToFineSearch::CoarseToFineSearch(CoarseToFineOptions options) : options_(options) {
  options_.Validate("grid");
}

Json CoarseToFineSearch::SettingsJson() const {
  return Json{{"kind", "grid"},
              {"grid_step_mm", options_.grid_step_mm},
              {"grid_step_deg", options_.grid_step_deg},
              {"min_step_fraction", options_.min_step_fraction}};
}

OptimizerSummary CoarseToFineSearch::Maximize(const Objective& objective, const SearchSpace& space,
                                              uint64_t /*seed: deterministic by construction*/,
                                              const GenerationCallback& callback) {
  space.Validate("search space");
  const auto start = std::chrono::steady_clock::now();
  OptimizerSummary summary;
  summary.termination = TerminationReason::kMaxGenerations;
  auto clamp_to_space = [&](Pose p) {
    for (int g = 0; g < Pose::kDimensions; ++g) p[g] = std::clamp(p[g], space.lower[g], space.upper[g]);
    return CanonicalPose(p);
  };
  double batch_sum = 0;
  int batch_count = 0;
  auto evaluate = [&](const Pose& p) {
    const double f = objective(p);
    summary.evaluations++;
    batch_sum += f;
    batch_count++;
    if (f > summary.best_fitness) {
      summary.best_fitness = f;
      summary.best_pose = p;
    }
    return f;
  };
  auto end_stage = [&]() {
    GenerationRecord record{summary.generations, summary.evaluations, summary.best_fitness,
                            batch_count ? batch_sum / batch_count : 0.0};
    summary.history.push_back(record);
    batch_sum = 0;
    batch_count = 0;
    summary.generations++;
    return callback && callback(GenerationInfo{record, summary.best_pose}) == CallbackResult::kStop;
  };

  // Stage 1: x, y, in-plane angle grid at mid depth, no tilt.
  const double z_mid = 0.5 * (space.lower.z_mm + space.upper.z_mm);
  const double e3_limit = std::min(std::abs(space.lower.e3), std::abs(space.upper.e3));
  const double max_angle = e3_limit >= 1.0 ? 180.0 : 2.0 * std::asin(e3_limit) * 180.0 / M_PI;
  for (double angle = -max_angle; angle < max_angle + 1e-9; angle += options_.grid_step_deg) {
    for (double y = space.lower.y_mm; y <= space.upper.y_mm + 1e-9; y += options_.grid_step_mm)
      for (double x = space.lower.x_mm; x <= space.upper.x_mm + 1e-9; x += options_.grid_step_mm) {
        Pose p = PoseFromEulerDeg(x, y, z_mid, angle);
        if (space.Contains(p)) evaluate(p);
      }
    if (end_stage()) {
      summary.termination = TerminationReason::kCallbackStop;
      break;
    }
  }
  // Stage 2: compass search in all six dimensions from the best grid point.
  if (summary.termination != TerminationReason::kCallbackStop) {
    double step[Pose::kDimensions];
    step[0] = step[1] = options_.grid_step_mm / 2;
    step[2] = (space.upper.z_mm - space.lower.z_mm) / 4;
    for (int g = 3; g < Pose::kDimensions; ++g) step[g] = (space.upper[g] - space.lower[g]) / 8;
    step[5] = std::sin(options_.grid_step_deg * M_PI / 360.0);
    auto min_step = [&](int g) { return (space.upper[g] - space.lower[g]) * options_.min_step_fraction; };
    bool any_large = true;
    while (any_large) {
      bool improved = false;
      for (int g = 0; g < Pose::kDimensions; ++g) {
        for (double sign : {1.0, -1.0}) {
          Pose p = summary.best_pose;
          p[g] += sign * step[g];
          p = clamp_to_space(p);
          const double before = summary.best_fitness;
          evaluate(p);
          improved |= summary.best_fitness > before;
        }
      }
      if (!improved) {
        any_large = false;
        for (int g = 0; g < Pose::kDimensions; ++g) {
          step[g] *= 0.5;
          any_large |= step[g] >= min_step(g);
        }
      }
      if (end_stage()) {
        summary.termination = TerminationReason::kCallbackStop;
        break;
      }
    }
  }
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace photomodel
