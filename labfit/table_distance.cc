#include "labfit/table_distance.h"

#include <cmath>

#include "reports/statistics.h"
#include "reports/table.h"

namespace photomodel {
namespace {

struct Residual {
  const GridValue* simulated;
  double measured;
};

// The cells of `simulated` that `measured` has, with the measured value.
std::vector<Residual> Matched(const FitnessGrid& simulated, const FitnessGrid& measured) {
  std::vector<Residual> out;
  for (const auto& v : simulated)
    if (const auto m = GridLookup(measured, v.light_source, v.cloth, v.lux)) out.push_back({&v, *m});
  return out;
}

}  // namespace

FitnessGrid CellsOf(const FitnessGrid& prediction, const FitnessGrid& cells) {
  FitnessGrid out;
  for (const auto& c : cells)
    if (const auto v = GridLookup(prediction, c.light_source, c.cloth, c.lux))
      out.push_back({c.light_source, c.cloth, c.lux, *v});
  return out;
}

std::string DistanceKindName(DistanceKind kind) {
  return kind == DistanceKind::kPlain ? "plain" : "cloth-centred";
}

std::optional<DistanceKind> ParseDistanceKind(const std::string& name) {
  if (name == "plain") return DistanceKind::kPlain;
  if (name == "cloth-centred") return DistanceKind::kClothCentred;
  return std::nullopt;
}

std::string DistanceKindText(DistanceKind kind) {
  return kind == DistanceKind::kPlain
             ? "plain RMS of the residuals (simulated - measured) over the fit cells (--distance plain)"
             : "cloth-centred RMS: the residuals (simulated - measured) less each cloth's mean "
               "residual over the fit cells, the mean residual of all fit cells kept; the same "
               "per-cloth offsets applied to the held-out cells (--distance cloth-centred)";
}

ClothOffsets EstimateClothOffsets(const FitnessGrid& simulated, const FitnessGrid& measured) {
  const std::vector<Residual> residuals = Matched(simulated, measured);
  ClothOffsets offsets;
  if (residuals.empty()) return offsets;
  std::map<std::string, std::pair<double, size_t>> sums;  // per cloth: sum, cells
  double total = 0;
  for (const auto& r : residuals) {
    const double d = r.simulated->value - r.measured;
    auto& s = sums[r.simulated->cloth];
    s.first += d;
    ++s.second;
    total += d;
  }
  const double global = total / static_cast<double>(residuals.size());
  for (const auto& [cloth, s] : sums) offsets[cloth] = s.first / static_cast<double>(s.second) - global;
  return offsets;
}

TableDistance Distance(const FitnessGrid& simulated, const FitnessGrid& measured,
                       const ClothOffsets& offsets) {
  const std::vector<Residual> residuals = Matched(simulated, measured);
  if (residuals.empty()) return TableDistance{0, NAN, NAN, NAN, NAN, NAN};
  std::vector<double> ours, theirs;
  double sum_sq = 0, centred_sq = 0;
  for (const auto& r : residuals) {
    const double d = r.simulated->value - r.measured;
    const auto offset = offsets.find(r.simulated->cloth);
    const double c = d - (offset == offsets.end() ? 0.0 : offset->second);
    sum_sq += d * d;
    centred_sq += c * c;
    ours.push_back(r.simulated->value);
    theirs.push_back(r.measured);
  }
  const double n = static_cast<double>(residuals.size());
  TableDistance d;
  d.cells = residuals.size();
  d.rms = std::sqrt(sum_sq / n);
  d.centred_rms = std::sqrt(centred_sq / n);
  d.pearson = PearsonR(ours, theirs);
  d.mean_simulated = Mean(ours);
  d.mean_measured = Mean(theirs);
  return d;
}

SplitDistance DistanceOnSplit(const FitnessGrid& prediction, const FitnessGrid& fit_cells,
                              const FitnessGrid& held_out_cells) {
  SplitDistance s;
  const FitnessGrid on_fit = CellsOf(prediction, fit_cells);
  const FitnessGrid on_held_out = CellsOf(prediction, held_out_cells);
  s.offsets = EstimateClothOffsets(on_fit, fit_cells);
  s.fit = Distance(on_fit, fit_cells, s.offsets);
  s.held_out = Distance(on_held_out, held_out_cells, s.offsets);
  FitnessGrid all_cells = fit_cells;
  all_cells.insert(all_cells.end(), held_out_cells.begin(), held_out_cells.end());
  s.all = Distance(prediction, all_cells, s.offsets);
  return s;
}

Json TableDistanceToJson(const TableDistance& d) {
  auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  return Json{{"cells", d.cells},
              {"rms", number(d.rms)},
              {"cloth_centred_rms", number(d.centred_rms)},
              {"pearson_r", number(d.pearson)},
              {"mean_simulated", number(d.mean_simulated)},
              {"mean_measured", number(d.mean_measured)}};
}

Json ClothOffsetsToJson(const ClothOffsets& offsets) {
  Json out = Json::object();
  for (const auto& [cloth, offset] : offsets) out[cloth] = offset;
  return out;
}

std::string DescribeDistance(const TableDistance& d) {
  return "RMS " + FormatNumber(d.rms, 3) + " (cloth-centred " + FormatNumber(d.centred_rms, 3) +
         "), Pearson r " + FormatNumber(d.pearson, 2) + " over " + std::to_string(d.cells) +
         " cells (mean " + FormatNumber(d.mean_simulated, 3) + " simulated, " +
         FormatNumber(d.mean_measured, 3) + " measured)";
}

}  // namespace photomodel
