#include "reports/bop_results.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "reports/bop_names.h"
#include "reports/table.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

bool Usable(const TrialRecord& t) {
  if (!HasEstimate(t) || !std::isfinite(t.fitness)) return false;
  for (int i = 0; i < Pose::kDimensions; ++i)
    if (!std::isfinite(t.best_pose[i])) return false;
  return true;
}

BopEstimate Estimate(const BopImage& image, const TrialRecord& t,
                     const RigidTransform& camera_from_hand, double seconds) {
  BopEstimate e;
  e.scene_id = image.scene_id;
  e.im_id = image.im_id;
  e.obj_id = image.obj_id;
  e.score = t.fitness;
  e.camera_from_model = camera_from_hand * PoseToTransform(t.best_pose);
  e.seconds = seconds;
  return e;
}

}  // namespace

std::vector<BopResultFile> MakeBopResults(const BopLayout& layout,
                                          const std::vector<TrialRecord>& trials,
                                          const RigidTransform& camera_from_hand,
                                          const std::string& dataset) {
  const auto settings = Settings(trials);
  const auto methods = BopMethodNames(settings);
  std::vector<BopResultFile> files;
  for (size_t s = 0; s < settings.size(); ++s) {
    std::set<int> trial_indices;
    for (const auto& t : trials)
      if (t.setting == settings[s]) trial_indices.insert(t.trial);

    BopResultFile best{BopResultFileName(methods[s], dataset), settings[s], std::nullopt, {}};
    std::vector<BopResultFile> per_trial;
    for (int k : trial_indices)
      per_trial.push_back(
          {BopResultFileName(BopTrialMethodName(methods[s], k), dataset), settings[s], k, {}});

    for (const auto& image : layout.images) {
      const TrialRecord* chosen = nullptr;
      double seconds = 0;
      for (const TrialRecord* t : image.trials) {
        if (t->setting != settings[s]) continue;
        seconds += t->wall_seconds;
        if (!Usable(*t)) continue;
        const auto k = std::distance(trial_indices.begin(), trial_indices.find(t->trial));
        per_trial[static_cast<size_t>(k)].estimates.push_back(
            Estimate(image, *t, camera_from_hand, t->wall_seconds));
        if (!chosen || t->fitness > chosen->fitness ||
            (t->fitness == chosen->fitness && t->trial < chosen->trial))
          chosen = t;
      }
      if (chosen) best.estimates.push_back(Estimate(image, *chosen, camera_from_hand, seconds));
    }
    files.push_back(std::move(best));
    for (auto& f : per_trial) files.push_back(std::move(f));
  }
  return files;
}

std::string BopResultsCsv(const std::vector<BopEstimate>& estimates) {
  std::ostringstream out;
  out << "scene_id,im_id,obj_id,score,R,t,time\n";
  for (const auto& e : estimates) {
    out << e.scene_id << "," << e.im_id << "," << e.obj_id << "," << ExactNumber(e.score) << ",";
    const Eigen::Matrix3d r = e.camera_from_model.linear();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out << (i || j ? " " : "") << ExactNumber(r(i, j));
    const Eigen::Vector3d t = e.camera_from_model.translation();
    out << "," << ExactNumber(t.x()) << " " << ExactNumber(t.y()) << " " << ExactNumber(t.z())
        << "," << ExactNumber(e.seconds) << "\n";
  }
  return out.str();
}

}  // namespace photomodel
