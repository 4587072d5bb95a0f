#include "labfit/lab_fit_report.h"

#include <algorithm>

#include "reports/table.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

// "No.1 +0.120, No.2 -0.034, ..." in the cloths' natural order.
std::string OffsetsText(const ClothOffsets& offsets) {
  std::vector<std::string> cloths;
  for (const auto& [cloth, offset] : offsets) cloths.push_back(cloth);
  std::sort(cloths.begin(), cloths.end(), NaturalLess);
  std::string text;
  for (const auto& c : cloths) {
    const double v = offsets.at(c);
    text += (text.empty() ? "" : ", ") + c + " " + (v >= 0 ? "+" : "") + FormatNumber(v, 3);
  }
  return text.empty() ? std::string("none") : text;
}

}  // namespace

std::string LabFitSummary(const LabFitInput& input, const LabFitResult& r) {
  std::string out = "fit-lab: " + input.table.source + ", " + std::to_string(r.fit_cells.size()) +
                    " fit cells (" + input.split.Describe() + "), " +
                    std::to_string(r.held_out_cells.size()) + " held out\n";
  out += "minimised: " + FitObjectiveText(input) + "\n";
  out += "CMA-ES: " + std::to_string(r.search.evaluations) + " evaluations (" +
         std::to_string(r.labs_simulated) + " distinct labs simulated), seed " +
         std::to_string(input.search.seed) + "; CPU " + FormatNumber(r.cpu_seconds, 1) +
         " s, wall " + FormatNumber(r.wall_seconds, 1) + " s\n\nfitted parameters:\n";
  const auto& set = input.parameters.parameters;
  for (size_t i = 0; i < set.size(); ++i) {
    const auto& p = set[i];
    out += "  " + p.pointer + " = " + r.fitted_values[i].dump() + "  (" + p.name + "; " +
           (p.IsChoice() ? std::to_string(p.choices.size()) + " choices"
                         : "bounds " + FormatNumber(p.lower, 4) + " - " + FormatNumber(p.upper, 4)) +
           ")\n";
  }
  out += "\ndistance to the table:\n";
  out += "  start lab, fit cells:      " + DescribeDistance(r.start_fit) + "\n";
  out += "  start lab, held-out cells: " + DescribeDistance(r.start_held_out) + "\n";
  out += "  fitted lab, fit cells:     " + DescribeDistance(r.fit) + "\n";
  out += "  fitted lab, held-out cells: " + DescribeDistance(r.held_out) + "\n";
  out += "  fitted lab, all cells:     " + DescribeDistance(r.all) + "\n";
  out += "  the fitted lab's cloth offsets (mean residual less the overall mean, fit cells): " +
         OffsetsText(r.offsets) + "\n";
  auto list = [](const std::vector<std::string>& cloths) {
    std::string text;
    for (const auto& c : cloths) text += (text.empty() ? "" : ", ") + c;
    return text.empty() ? std::string("none") : text;
  };
  out += "cloths without a photo-model (F = 0): start lab " + list(r.start_without_model) +
         "; fitted lab " + list(r.fitted_without_model) + "; " +
         std::to_string(r.labs_without_a_model) + " of the labs searched lost at least one\n";
  out += "\nclaims (held-out cells | whole prediction | the measured table):\n";
  for (size_t i = 0; i < r.claims_predicted.size(); ++i) {
    out += "  " + r.claims_predicted[i].id + ": " + ToString(r.claims_held_out[i].verdict) + " | " +
           ToString(r.claims_predicted[i].verdict) + " | " + ToString(r.claims_measured[i].verdict) +
           "\n      held out: " + r.claims_held_out[i].numbers +
           "\n      prediction: " + r.claims_predicted[i].numbers + "\n";
  }
  return out;
}

std::string LabScoreSummary(const LabFitInput& input, const LabScore& s) {
  std::string out = "fit-lab --evaluate: " + (input.base_source.empty() ? "{}" : input.base_source) +
                    (s.preset.empty() ? "" : " (preset " + s.preset + ")") + " on " +
                    input.table.source + "; CPU " + FormatNumber(s.cpu_seconds, 1) + " s\n";
  out += "  cells of the fit part (" + input.split.Describe() + "): " + DescribeDistance(s.fit) + "\n";
  out += "  the other cells:  " + DescribeDistance(s.held_out) + "\n";
  out += "  all cells:        " + DescribeDistance(s.all) + "\n";
  out += "  cloth offsets of the cloth-centred RMS (fit part): " + OffsetsText(s.offsets) + "\n";
  std::string missing;
  for (const auto& c : s.without_model) missing += (missing.empty() ? "" : ", ") + c;
  out += "cloths without a photo-model (F = 0): " + (missing.empty() ? std::string("none") : missing) + "\n";
  out += "\nclaims (this lab's prediction | the measured table):\n";
  for (size_t i = 0; i < s.claims_predicted.size(); ++i)
    out += "  " + s.claims_predicted[i].id + ": " + ToString(s.claims_predicted[i].verdict) + " | " +
           ToString(s.claims_measured[i].verdict) + "\n      " + s.claims_predicted[i].numbers + "\n";
  return out;
}

std::string LabFitCellsCsv(const LabFitResult& r) {
  std::string out = "cloth,light_source,lux,part,measured,start,fitted\n";
  for (const auto* part : {&r.fit_cells, &r.held_out_cells})
    for (const auto& c : *part) {
      const auto start = GridLookup(r.start_prediction, c.light_source, c.cloth, c.lux);
      const auto fitted = GridLookup(r.fitted_prediction, c.light_source, c.cloth, c.lux);
      out += CsvField(c.cloth) + "," + CsvField(c.light_source) + "," + LuxText(c.lux) + "," +
             (part == &r.fit_cells ? "fit" : "held_out") + "," + FormatNumber(c.value, 4) + "," +
             (start ? FormatNumber(*start, 4) : "") + "," + (fitted ? FormatNumber(*fitted, 4) : "") + "\n";
    }
  return out;
}

}  // namespace photomodel
