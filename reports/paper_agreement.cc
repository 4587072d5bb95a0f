#include "reports/paper_agreement.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "reports/fitness_cells.h"
#include "reports/gnuplot.h"
#include "reports/palettes.h"
#include "reports/statistics.h"
#include "reports/trial_groups.h"

namespace photomodel {

std::optional<PaperAgreement> ComparePaper(const ReportContext& c,
                                           const std::vector<const TrialRecord*>& trials) {
  if (!c.paper) return std::nullopt;
  PaperAgreement a;
  for (const auto& v : GridOfBest(FitnessCells(trials, c.recognition_threshold)))
    if (const auto p = c.paper->Fitness(v.light_source, v.lux, v.cloth))
      a.cells.push_back({v.light_source, v.cloth, v.lux, v.value, *p});
  if (a.cells.size() < 3) return std::nullopt;
  std::vector<double> ours, theirs;
  double sum_sq = 0;
  for (const auto& cell : a.cells) {
    ours.push_back(cell.ours);
    theirs.push_back(cell.paper);
    sum_sq += (cell.ours - cell.paper) * (cell.ours - cell.paper);
    auto it = std::find_if(a.by_light.begin(), a.by_light.end(), [&](const PaperLightMeans& m) {
      return m.light_source == cell.light_source;
    });
    if (it == a.by_light.end()) it = a.by_light.insert(a.by_light.end(), {cell.light_source});
    ++it->cells;
    it->ours += cell.ours;
    it->paper += cell.paper;
  }
  for (auto& m : a.by_light) {
    m.ours /= static_cast<double>(m.cells);
    m.paper /= static_cast<double>(m.cells);
  }
  a.pearson_r = PearsonR(ours, theirs);
  a.rms = std::sqrt(sum_sq / static_cast<double>(a.cells.size()));
  a.mean_ours = Mean(ours);
  a.mean_paper = Mean(theirs);
  return a;
}

std::string PaperAgreementText(const PaperAgreement& a) {
  std::string by_light;
  for (const auto& m : a.by_light)
    by_light += (by_light.empty() ? "" : ", ") + m.light_source + " " + FormatNumber(m.ours, 3) +
                " vs " + FormatNumber(m.paper, 3);
  return "Against the paper's Tables 1-2 (" + std::to_string(a.cells.size()) +
         " cells, best of trials as the paper's one result): Pearson r = " +
         FormatNumber(a.pearson_r, 2) + ", RMS difference " + FormatNumber(a.rms, 3) + ", mean " +
         FormatNumber(a.mean_ours, 3) + " (ours) vs " + FormatNumber(a.mean_paper, 3) +
         " (paper); per light source (ours vs paper): " + by_light + ".";
}

Figure PaperScatterFigure(const PaperAgreement& a) {
  std::ostringstream data, gp;
  double low = 1e300, high = -1e300;
  data << "# one block per light source (index k): paper ours cloth lux\n";
  for (size_t k = 0; k < a.by_light.size(); ++k) {
    data << "# " << a.by_light[k].light_source << "\n";
    for (const auto& cell : a.cells)
      if (cell.light_source == a.by_light[k].light_source) {
        data << DatNumber(cell.paper) << " " << DatNumber(cell.ours) << " \"" << cell.cloth << "\" "
             << LuxText(cell.lux) << "\n";
        low = std::min({low, cell.paper, cell.ours});
        high = std::max({high, cell.paper, cell.ours});
      }
    data << "\n\n";
  }
  // A square plot with the same range on both axes, so the y = x line is the diagonal.
  const double margin = 0.05 * std::max(high - low, 0.1);
  std::ostringstream range;
  range << "[" << DatNumber(std::max(0.0, low - margin)) << ":" << DatNumber(high + margin) << "]";
  gp << "set title 'Ours against the paper, cell by cell (Tables 1-2)'\n"
     << "set xlabel \"the paper's fitness\"\nset ylabel 'ours: best of trials'\n"
     << "set size ratio -1\nset xrange " << range.str() << "\nset yrange " << range.str() << "\n"
     << "set grid\nset key outside right top\nplot \\\n"
     << "  x with lines dt 2 lw 1.5 lc rgb '#555555' title 'y = x', \\\n";
  const int markers[] = {7, 5, 9, 11};
  for (size_t k = 0; k < a.by_light.size(); ++k)
    gp << "  'paper_scatter.dat' index " << k << " using 1:2 with points pt " << markers[k % 4]
       << " ps 1.2 " << SeriesLineColour(k) << " title "
       << GnuplotQuote(a.by_light[k].light_source + " (" + std::to_string(a.by_light[k].cells) +
                       " cells)")
       << (k + 1 < a.by_light.size() ? ", \\\n" : "\n");
  Figure f("paper_scatter", "Ours against the paper's Tables 1-2",
           "Each point one cloth x light x lux cell: x the paper's value, y the best of our trials "
           "(the paper reports one GA result per cell); dashed: y = x. " +
               PaperAgreementText(a) + " Values: tables/fitness.csv (best_fitness, paper_fitness).",
           data.str(), gp.str());
  f.width = 820;
  f.height = 600;
  return f;
}

}  // namespace photomodel
