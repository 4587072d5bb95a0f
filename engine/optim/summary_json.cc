#include "engine/optim/summary_json.h"

#include "engine/pose_json.h"

namespace photomodel {

Json VoteCountsToJson(const VoteCounts& c) {
  return Json{{"in_match", c.in_match},           {"in_background", c.in_background},
              {"in_other", c.in_other},           {"in_outside", c.in_outside},
              {"out_background", c.out_background}, {"out_other", c.out_other},
              {"out_outside", c.out_outside}};
}

Json FitnessResultToJson(const FitnessResult& r) {
  return Json{{"f", r.f},
              {"f_left", r.f_left},
              {"f_right", r.f_right},
              {"counts_left", VoteCountsToJson(r.counts[0])},
              {"counts_right", VoteCountsToJson(r.counts[1])}};
}

Json OptimizerSummaryToJson(const OptimizerSummary& s, bool with_history) {
  Json j{{"termination", ToString(s.termination)},
         {"best_pose", PoseToJson(s.best_pose)},
         {"best_fitness", s.best_fitness},
         {"generations", s.generations},
         {"evaluations", s.evaluations},
         {"wall_seconds", s.wall_seconds}};
  if (with_history) {
    Json h = Json::array();
    for (const auto& g : s.history)
      h.push_back({g.generation, g.evaluations, g.best_fitness, g.mean_fitness});
    j["history_columns"] = {"generation", "evaluations", "best_fitness", "mean_fitness"};
    j["history"] = h;
  }
  return j;
}

}  // namespace photomodel
