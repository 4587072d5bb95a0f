#include "labfit/lab_preset.h"

#include "datasets/data_path.h"
#include "engine/batch/manifest.h"

namespace photomodel {
namespace {

Json ClaimsJson(const std::vector<ClaimResult>& claims) {
  Json out = Json::object();
  for (const auto& c : claims) out[c.id] = {{"verdict", ToString(c.verdict)}, {"numbers", c.numbers}};
  return out;
}

}  // namespace

Json LabPresetJson(const LabFitInput& input, const LabFitResult& r, const std::string& description,
                   const PresetProvenanceFacts& facts) {
  Json parameters = Json::array();
  const auto& set = input.parameters.parameters;
  for (size_t i = 0; i < set.size(); ++i) {
    Json p = {{"name", set[i].name}, {"pointer", set[i].pointer}, {"value", r.fitted_values[i]}};
    if (set[i].IsChoice())
      p["choices"] = set[i].choices;
    else
      p["bounds"] = {set[i].lower, set[i].upper};
    p["source"] = set[i].source;
    parameters.push_back(p);
  }
  Json provenance = {
      {"fitted_by", "photomodel fit-lab (docs/lab_fit.md)"},
      {"command", facts.command},
      {"date", facts.date},
      {"program", ProvenanceJson()},
      {"parameter_set", DataRelativePath(input.parameters.path)},
      {"parameters", parameters},
      {"table", DataRelativePath(input.table.source)},
      {"split", {{"fit", input.split.Describe()},
                 {"fit_cells", r.fit_cells.size()},
                 {"held_out_cells", r.held_out_cells.size()}}},
      {"objective", FitObjectiveText(input)},
      {"distance", DistanceKindName(input.distance)},
      {"model_reference", {{"light_source", input.evaluation.model_reference.light_source},
                           {"lux", input.evaluation.model_reference.lux}}},
      {"repeats", input.evaluation.repeats},
      {"optimizer", {{"kind", "cmaes (pagmo)"},
                     {"population", input.search.PopulationFor(set.size())},
                     {"generations", input.search.generations},
                     {"sigma0", input.search.sigma0},
                     {"seed", input.search.seed},
                     {"evaluations", r.search.evaluations},
                     {"labs_simulated", r.labs_simulated},
                     {"labs_without_a_model", r.labs_without_a_model}}},
      {"cloths_without_a_model", {{"start", r.start_without_model}, {"fitted", r.fitted_without_model}}},
      {"start", {{"preset", r.start_preset.empty() ? Json(nullptr) : Json(r.start_preset)},
                 {"settings", r.start},
                 {"fit", TableDistanceToJson(r.start_fit)},
                 {"held_out", TableDistanceToJson(r.start_held_out)},
                 {"cloth_offsets", ClothOffsetsToJson(r.start_offsets)}}},
      {"fit", TableDistanceToJson(r.fit)},
      {"held_out", TableDistanceToJson(r.held_out)},
      {"all_cells", TableDistanceToJson(r.all)},
      {"cloth_offsets", ClothOffsetsToJson(r.offsets)},
      {"claims_on_held_out", ClaimsJson(r.claims_held_out)},
      {"claims_on_prediction", ClaimsJson(r.claims_predicted)},
      {"claims_on_table", ClaimsJson(r.claims_measured)},
      {"cpu_seconds", r.cpu_seconds},
      {"wall_seconds", r.wall_seconds}};
  return Json{{"description", description}, {"provenance", provenance}, {"simulate", r.fitted}};
}

}  // namespace photomodel
