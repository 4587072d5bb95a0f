#include "reports/bop_export.h"

#include <algorithm>
#include <sstream>

#include "reports/table.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

struct Condition {
  std::string light;
  double lux;
};

std::vector<Condition> Conditions(const std::vector<TrialRecord>& all) {
  std::vector<Condition> out;
  for (const auto& light : LightSources(all))
    for (double lux : LuxLevels(all))
      if (std::any_of(all.begin(), all.end(), [&](const TrialRecord& t) {
            return t.light_source == light && SameLux(t.lux, lux);
          }))
        out.push_back({light, lux});
  return out;
}

int SceneId(const std::vector<Condition>& conditions, const TrialRecord& t) {
  for (size_t i = 0; i < conditions.size(); ++i)
    if (conditions[i].light == t.light_source && SameLux(conditions[i].lux, t.lux))
      return static_cast<int>(i + 1);
  return 0;
}

}  // namespace

std::string BopResultsCsv(const std::vector<const TrialRecord*>& trials,
                          const std::vector<TrialRecord>& all,
                          const RigidTransform& camera_from_hand) {
  const auto cloths = Cloths(all);
  const auto conditions = Conditions(all);
  std::ostringstream out;
  out << "scene_id,im_id,obj_id,score,R,t,time\n";
  for (const auto* t : trials) {
    if (!HasEstimate(*t)) continue;  // a placeholder pose is no hypothesis
    const RigidTransform m = camera_from_hand * PoseToTransform(t->best_pose);
    const int obj_id =
        static_cast<int>(std::find(cloths.begin(), cloths.end(), t->cloth) - cloths.begin()) + 1;
    out << SceneId(conditions, *t) << "," << t->repeat << "," << obj_id << ","
        << ExactNumber(t->fitness) << ",";
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out << (r || c ? " " : "") << ExactNumber(m.linear()(r, c));
    out << "," << ExactNumber(m.translation().x()) << " " << ExactNumber(m.translation().y()) << " "
        << ExactNumber(m.translation().z()) << "," << ExactNumber(t->wall_seconds) << "\n";
  }
  return out.str();
}

std::string BopIdsCsv(const std::vector<TrialRecord>& all) {
  std::ostringstream out;
  out << "kind,id,name\n";
  const auto cloths = Cloths(all);
  for (size_t i = 0; i < cloths.size(); ++i)
    out << "obj_id," << i + 1 << "," << CsvField(cloths[i]) << "\n";
  const auto conditions = Conditions(all);
  for (size_t i = 0; i < conditions.size(); ++i)
    out << "scene_id," << i + 1 << ","
        << CsvField(conditions[i].light + " " + LuxText(conditions[i].lux) + " lx") << "\n";
  return out.str();
}

}  // namespace photomodel
