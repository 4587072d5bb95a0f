#include "reports/simulated_lab.h"

#include "datasets/simulation_preset.h"
#include "engine/error.h"
#include "reports/table.h"

namespace photomodel {
namespace {

// "RMS 0.448, r 0.09 over 72 cells" from a fit-lab distance object.
std::string DistanceText(const Json& d) {
  if (!d.is_object() || !d.contains("rms")) return "not recorded";
  const std::string centred =
      d.contains("cloth_centred_rms") && d["cloth_centred_rms"].is_number()
          ? " (cloth-centred " + FormatNumber(d["cloth_centred_rms"].get<double>()) + ")"
          : "";
  return "RMS " + FormatNumber(d.value("rms", 0.0)) + centred + ", Pearson r " +
         FormatNumber(d.value("pearson_r", 0.0), 2) + " over " +
         std::to_string(d.value("cells", 0)) + " cells (mean " +
         FormatNumber(d.value("mean_simulated", 0.0)) + " simulated, " +
         FormatNumber(d.value("mean_measured", 0.0)) + " measured)";
}

std::string ValueText(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return FormatNumber(v.get<double>(), 1);
  return v.dump();
}

}  // namespace

std::vector<std::string> PresetFacts(const std::string& name, const std::string& description,
                                     const Json& provenance) {
  std::vector<std::string> facts;
  facts.push_back("Simulated lab: preset `" + name + "` (`datasets/presets/" + name +
                  ".json` as in this checkout): " + description);
  if (!provenance.is_object() || !provenance.contains("fitted_by")) {
    facts.push_back("Lab preset `" + name + "`: set by hand (its provenance names the sources); "
                    "not fitted to a measured table");
    return facts;
  }
  std::string fitted;
  if (provenance.contains("parameters") && provenance["parameters"].is_array())
    for (const Json& p : provenance["parameters"]) {
      if (!fitted.empty()) fitted += "; ";
      fitted += p.value("name", std::string("?")) + " " +
                (p.contains("value") ? ValueText(p["value"]) : std::string("?"));
    }
  facts.push_back("Lab preset `" + name + "` was fitted by `photomodel fit-lab` on " +
                  provenance.value("date", std::string("an unrecorded date")) + " to " +
                  provenance.value("table", std::string("a measured table")) + ", objective: " +
                  provenance.value("objective", std::string("not recorded")) +
                  ". Fitted values: " + (fitted.empty() ? "not recorded" : fitted) + ".");
  const std::string split =
      provenance.contains("split") ? provenance["split"].value("fit", std::string()) : std::string();
  facts.push_back("Its distance to that table: fit cells (" + split + ") " +
                  DistanceText(provenance.value("fit", Json())) + "; held-out cells " +
                  DistanceText(provenance.value("held_out", Json())) +
                  " (docs/lab_fit.md; F at the fit's own frames, not this run's)");
  return facts;
}

std::vector<std::string> SimulatedLabFacts(const Json& spec) {
  if (!spec.is_object() || !spec.contains("dataset") || !spec["dataset"].is_object() ||
      !spec["dataset"].contains("simulate"))
    return {};
  const Json& simulate = spec["dataset"]["simulate"];
  if (!simulate.is_object() || !simulate.contains("preset") || !simulate["preset"].is_string())
    return {"Simulated lab: no preset (the simulator's plain defaults and the spec's own keys; "
            "`spec.resolved.json`)"};
  const std::string name = simulate["preset"].get<std::string>();
  try {
    const SimulationPreset preset = LoadSimulationPreset(name, "spec.resolved.json: dataset.simulate.preset");
    std::vector<std::string> facts = PresetFacts(name, preset.description, preset.provenance);
    if (simulate.size() > 1)
      facts.push_back("The spec overrides some of the preset's keys (`spec.resolved.json`)");
    return facts;
  } catch (const InputError& e) {
    return {"Simulated lab: preset `" + name + "`, which this checkout cannot read: " + e.what()};
  }
}

}  // namespace photomodel
