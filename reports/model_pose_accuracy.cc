#include "reports/model_pose_accuracy.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "reports/model_pose_errors.h"
#include "reports/statistics.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

struct ModelErrors {
  double add_mm, mssd_mm, mspd_px;
  double diameter_mm;
};

// Every trial with a ground truth and a model, its three errors computed once.
std::map<const TrialRecord*, ModelErrors> ComputeErrors(
    const RunData& run, const std::map<std::string, ObjectModel>& objects) {
  std::map<const TrialRecord*, ModelErrors> errors;
  for (const auto& t : run.trials) {
    const auto object = objects.find(t.cloth);
    if (!t.ground_truth || object == objects.end()) continue;
    const ObjectModel& o = object->second;
    ModelErrors e;
    // ADD has no symmetries by definition; MSSD and MSPD take the nearest of the truth's
    // symmetric turns, as BOP does with an object's symmetries.
    e.add_mm = AddError(t.best_pose, *t.ground_truth, o);
    e.mssd_mm = MssdError(t.best_pose, *t.ground_truth, o);
    e.mspd_px = run.rig ? MspdError(t.best_pose, *t.ground_truth, o, run.rig->left) : NAN;
    for (double turn : t.symmetries_deg) {
      const Pose truth = TurnedTruth(*t.ground_truth, turn, t.symmetry_centre_mm);
      e.mssd_mm = std::min(e.mssd_mm, MssdError(t.best_pose, truth, o));
      if (run.rig) e.mspd_px = std::min(e.mspd_px, MspdError(t.best_pose, truth, o, run.rig->left));
    }
    e.diameter_mm = o.diameter_mm;
    errors[&t] = e;
  }
  return errors;
}

Table ObjectsTable(const std::map<std::string, ObjectModel>& objects,
                   const std::map<std::string, PhotoModel>& models) {
  Table table;
  table.id = "object_models";
  table.title = "Object models: the photo-models' S_in points (models/<cloth>.json)";
  table.columns = {"cloth", "model_points", "diameter_mm", "add_threshold_mm"};
  std::vector<std::string> cloths;
  for (const auto& [cloth, object] : objects) cloths.push_back(cloth);
  std::sort(cloths.begin(), cloths.end(), NaturalLess);
  for (const auto& cloth : cloths) {
    const ObjectModel& o = objects.at(cloth);
    table.AddRow({cloth, Cell::Integer(models.at(cloth).inner_count()),
                  Cell::Number(o.diameter_mm, 1),
                  Cell::Number(kAddThresholdFraction * o.diameter_mm, 1)});
  }
  return table;
}

}  // namespace

void AddModelPoseAccuracy(const ReportContext& c, const std::vector<TrialGroup>& groups,
                          Section& s) {
  const RunData& run = *c.run;
  if (run.models.empty()) {
    s.Add(
        Paragraph{"ADD, MSSD and MSPD are **not computable** for this run: its directory has no "
                  "`models/` (the photo-models; runs made before the runner wrote them)."});
    return;
  }
  std::map<std::string, ObjectModel> objects;
  for (const auto& [cloth, model] : run.models)
    objects.emplace(cloth, MakeObjectModel(model, run.dir + "/models/" + cloth + ".json"));
  const auto errors = ComputeErrors(run, objects);
  const int width = run.rig ? run.rig->left.camera.width : 640;
  const double px_scale = width / 640.0;  // BOP's r: thresholds scale with the image width

  s.Add(Paragraph{
      "ADD (mean distance of the model points under the two poses), MSSD (their largest "
      "distance) and MSPD (the largest distance of their projections in the left camera, px), "
      "as the BOP toolkit defines them, on the S_in points of each cloth's photo-model. MSSD "
      "and MSPD take the nearest of the ground truth's symmetric turns that the dataset "
      "declares (trial field `symmetries_deg`: the simulator's No.11, plain white, looks the "
      "same turned by 180 degrees); ADD, by its definition, takes none. The te, re and correct "
      "columns elsewhere use the same nearest turn (`symmetry_deg`). A pose is correct for ADD when ADD <= 0.1 d (d = the model's "
      "diameter); AR_MSSD is the mean recall over MSSD <= tau d, tau = 0.05, 0.10, ..., 0.50; "
      "AR_MSPD the mean recall over MSPD <= tau w/640 px, tau = 5, 10, ..., 50 (w = " +
      std::to_string(width) + " px). " + std::to_string(errors.size()) +
      " trials have a ground truth and a model." +
      (run.rig ? "" : " MSPD is not computable: the run directory has no `rig.json`.")});
  s.Add(ObjectsTable(objects, run.models));

  // The row's error columns: trials, medians and BOP recalls of the given trials.
  const auto stats = [&](const std::vector<const TrialRecord*>& trials) {
    std::vector<double> add, mssd, mspd, add_rel, mssd_rel, mspd_rel;
    for (const auto* t : trials) {
      const auto it = errors.find(t);
      if (it == errors.end()) continue;
      const ModelErrors& e = it->second;
      add.push_back(e.add_mm);
      mssd.push_back(e.mssd_mm);
      add_rel.push_back(e.add_mm / e.diameter_mm);
      mssd_rel.push_back(e.mssd_mm / e.diameter_mm);
      if (!std::isnan(e.mspd_px)) {
        mspd.push_back(e.mspd_px);
        mspd_rel.push_back(e.mspd_px / px_scale);
      }
    }
    if (add.empty()) return std::vector<Cell>{};
    return std::vector<Cell>{Cell::Integer(static_cast<long long>(add.size())),
                             Cell::Number(Median(add), 2),
                             Cell::Number(Median(mssd), 2),
                             Cell::Number(Median(mspd), 2),
                             Cell::Number(RecallCurve(add_rel, {kAddThresholdFraction})[0]),
                             Cell::Number(AverageRecall(mssd_rel, MssdThresholdFractions())),
                             Cell::Number(AverageRecall(mspd_rel, MspdThresholdsPx(640)))};
  };
  const std::vector<std::string> stat_columns = {
      "trials",          "add_median_mm", "mssd_median_mm", "mspd_median_px",
      "recall_add_0.1d", "ar_mssd",       "ar_mspd"};
  const auto with_keys = [](std::vector<Cell> keys, const std::vector<Cell>& values) {
    keys.insert(keys.end(), values.begin(), values.end());
    return keys;
  };

  Table table;
  table.id = "pose_errors_model";
  table.title = "ADD, MSSD, MSPD: medians and BOP recalls";
  table.columns = {"setting", "light_source", "lux"};
  table.columns.insert(table.columns.end(), stat_columns.begin(), stat_columns.end());
  for (const auto& g : groups)
    if (const auto values = stats(g.trials); !values.empty())
      table.AddRow(with_keys({g.setting, g.light, g.lux}, values));
  s.Add(table);

  Table by_cloth;
  by_cloth.id = "pose_errors_model_by_cloth";
  by_cloth.title = "ADD, MSSD, MSPD per cloth (all light sources and lux)";
  by_cloth.columns = {"setting", "cloth"};
  by_cloth.columns.insert(by_cloth.columns.end(), stat_columns.begin(), stat_columns.end());
  for (const auto& setting : Settings(run.trials))
    for (const auto& cloth : Cloths(run.trials)) {
      const auto trials = Select(run.trials, [&](const TrialRecord& t) {
        return t.setting == setting && t.cloth == cloth;
      });
      if (const auto values = stats(trials); !values.empty())
        by_cloth.AddRow(with_keys({setting, cloth}, values));
    }
  s.Add(by_cloth);

  auto relative = [&](double ModelErrors::*field, bool by_diameter) -> TrialValue {
    return [&errors, field, by_diameter, px_scale](const TrialRecord& t) -> std::optional<double> {
      const auto it = errors.find(&t);
      if (it == errors.end() || std::isnan(it->second.*field)) return std::nullopt;
      return it->second.*field / (by_diameter ? it->second.diameter_mm : px_scale);
    };
  };
  s.Add(RecallFigure("recall_add", "Recall over ADD / diameter", "fraction of d", groups,
                     relative(&ModelErrors::add_mm, true), 0.5));
  s.Add(RecallFigure("recall_mssd", "Recall over MSSD / diameter", "fraction of d", groups,
                     relative(&ModelErrors::mssd_mm, true), 0.5));
  if (run.rig)
    s.Add(RecallFigure("recall_mspd", "Recall over MSPD (px at 640 px width)", "px", groups,
                       relative(&ModelErrors::mspd_px, false), 50));
}

}  // namespace photomodel
