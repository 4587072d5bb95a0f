#include "labfit/table_distance.h"

#include <cmath>

#include "reports/statistics.h"
#include "reports/table.h"

namespace photomodel {

TableDistance Distance(const FitnessGrid& simulated, const FitnessGrid& measured) {
  std::vector<double> ours, theirs;
  for (const auto& v : simulated)
    if (const auto m = GridLookup(measured, v.light_source, v.cloth, v.lux)) {
      ours.push_back(v.value);
      theirs.push_back(*m);
    }
  TableDistance d;
  d.cells = ours.size();
  if (ours.empty()) return TableDistance{0, NAN, NAN, NAN, NAN};
  double sum_sq = 0;
  for (size_t i = 0; i < ours.size(); ++i) sum_sq += (ours[i] - theirs[i]) * (ours[i] - theirs[i]);
  d.rms = std::sqrt(sum_sq / static_cast<double>(ours.size()));
  d.pearson = PearsonR(ours, theirs);
  d.mean_simulated = Mean(ours);
  d.mean_measured = Mean(theirs);
  return d;
}

Json TableDistanceToJson(const TableDistance& d) {
  auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  return Json{{"cells", d.cells},
              {"rms", number(d.rms)},
              {"pearson_r", number(d.pearson)},
              {"mean_simulated", number(d.mean_simulated)},
              {"mean_measured", number(d.mean_measured)}};
}

std::string DescribeDistance(const TableDistance& d) {
  return "RMS " + FormatNumber(d.rms, 3) + ", Pearson r " + FormatNumber(d.pearson, 2) + " over " +
         std::to_string(d.cells) + " cells (mean " + FormatNumber(d.mean_simulated, 3) +
         " simulated, " + FormatNumber(d.mean_measured, 3) + " measured)";
}

}  // namespace photomodel
