#include "reports/fitness_tables.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "reports/fitness_cells.h"
#include "reports/gnuplot.h"
#include "reports/palettes.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

std::optional<double> PaperValue(const ReportContext& c, const std::string& light, double lux,
                                 const std::string& cloth) {
  if (!c.paper) return std::nullopt;
  return c.paper->Fitness(light, lux, cloth);
}

double OrNan(const std::optional<double>& v) { return v ? *v : std::nan(""); }

// Long format: one row per cell; the CSV of record.
Table LongTable(const ReportContext& c, const std::string& setting,
                const std::vector<FitnessCell>& cells, const std::string& id) {
  Table t;
  t.id = id;
  t.title = "Best fitness per light source, cloth and lux (setting " + setting + ")";
  t.columns = {
      "setting",          "light_source", "cloth",        "lux",           "trials",
      "mean_fitness",     "sd_fitness",   "best_fitness", "paper_fitness", "best_minus_paper",
      "recognized_trials"};
  for (const auto& cell : cells) {
    const double paper = OrNan(PaperValue(c, cell.light_source, cell.lux, cell.cloth));
    t.AddRow({setting, cell.light_source, cell.cloth, LuxText(cell.lux),
              Cell::Integer(static_cast<long long>(cell.trials)), Cell::Number(cell.mean),
              Cell::Number(cell.sd), Cell::Number(cell.best), Cell::Number(paper),
              Cell::Number(cell.best - paper),
              Cell::Integer(static_cast<long long>(cell.recognized))});
  }
  t.note =
      "mean and sd over the trials of a cell (sd needs 2 trials); best = the best of trials, "
      "comparable to the paper's single GA result per cell.";
  return t;
}

// The cloths (natural order) and lux levels (ascending) that have cells under `light`.
std::pair<std::vector<std::string>, std::vector<double>> ClothsAndLuxes(
    const std::vector<FitnessCell>& cells, const std::string& light) {
  std::vector<std::string> cloths;
  std::vector<double> luxes;
  for (const auto& cell : cells) {
    if (cell.light_source != light) continue;
    if (std::find(cloths.begin(), cloths.end(), cell.cloth) == cloths.end())
      cloths.push_back(cell.cloth);
    if (std::none_of(luxes.begin(), luxes.end(), [&](double l) { return SameLux(l, cell.lux); }))
      luxes.push_back(cell.lux);
  }
  std::sort(cloths.begin(), cloths.end(), NaturalLess);
  std::sort(luxes.begin(), luxes.end());
  return {cloths, luxes};
}

// Wide format as in the paper: rows lux, columns cloths.
Table WideTable(const ReportContext& c, const std::string& setting, const std::string& light,
                const std::vector<FitnessCell>& cells, const std::string& id) {
  const auto [cloths, luxes] = ClothsAndLuxes(cells, light);
  Table t;
  t.id = id;
  const int number = PaperTableNumber(light);
  t.title = (number ? "Table " + std::to_string(number) + ": " : std::string("Table: ")) + light +
            " light (setting " + setting + ")";
  t.columns = {"lux"};
  for (const auto& cloth : cloths) t.columns.push_back(cloth);
  for (double lux : luxes) {
    std::vector<Cell> row = {LuxText(lux)};
    for (const auto& cloth : cloths) {
      std::string text = "-";
      for (const auto& cell : cells)
        if (cell.light_source == light && cell.cloth == cloth && SameLux(cell.lux, lux)) {
          text = FormatNumber(cell.mean) + (cell.trials > 1 ? " ± " + FormatNumber(cell.sd) : "") +
                 " [" + FormatNumber(cell.best) + "]";
          const auto paper = PaperValue(c, light, lux, cloth);
          text += " (" + (paper ? FormatNumber(*paper) : std::string("-")) + ")";
        }
      row.push_back(text);
    }
    t.AddRow(row);
  }
  t.note = "Each cell: mean ± sd over trials [best of trials] (paper's value).";
  return t;
}

Figure FitnessFigure(const ReportContext& c, const std::string& setting, const std::string& light,
                     const std::vector<FitnessCell>& cells, const std::string& id) {
  const auto [cloths, luxes] = ClothsAndLuxes(cells, light);

  std::ostringstream data;
  data << "# index cloth";
  for (double lux : luxes) {
    const std::string l = LuxText(lux);
    data << " mean_" << l << " sd_" << l << " best_" << l << " paper_" << l;
  }
  data << "\n";
  for (size_t i = 0; i < cloths.size(); ++i) {
    data << i + 1 << " \"" << cloths[i] << "\"";
    for (double lux : luxes) {
      double mean = NAN, sd = NAN, best = NAN;
      for (const auto& cell : cells)
        if (cell.light_source == light && cell.cloth == cloths[i] && SameLux(cell.lux, lux)) {
          mean = cell.mean;
          sd = cell.trials > 1 ? cell.sd : 0;
          best = cell.best;
        }
      data << " " << DatNumber(mean) << " " << DatNumber(sd) << " " << DatNumber(best) << " "
           << DatNumber(OrNan(PaperValue(c, light, lux, cloths[i])));
    }
    data << "\n";
  }
  const std::string text = data.str();

  // Cloths are categories: grouped points (one column of lux levels per cloth, dodged), no lines
  // between cloths; Okabe-Ito colours and a marker shape per lux, so print in grey still works.
  const std::vector<int> filled = {7, 5, 9, 11, 13}, open = {6, 4, 8, 10, 12};
  const double group_width = 0.72;
  std::ostringstream gp;
  gp << "set datafile missing 'NaN'\n"
     << "set title "
     << GnuplotQuote("Fitness of each cloth, " + light + " light (setting " + setting + ")") << "\n"
     << "set xlabel 'cloth'\nset ylabel 'fitness of the best individual'\n"
     << "set key outside right top\nset grid ytics\n"
     << "set xrange [0.5:" << cloths.size() + 0.5 << "]\nset xtics (";
  for (size_t i = 0; i < cloths.size(); ++i)
    gp << (i ? ", " : "") << GnuplotQuote(cloths[i]) << " " << i + 1;
  gp << ") scale 0\n";
  for (size_t i = 1; i < cloths.size(); ++i)
    gp << "set arrow " << i << " from " << i + 0.5 << ", graph 0 to " << i + 0.5
       << ", graph 1 nohead lc rgb '#cccccc'\n";
  gp << "threshold = " << ExactNumber(c.recognition_threshold) << "\n"
     << "plot \\\n";
  for (size_t k = 0; k < luxes.size(); ++k) {
    const size_t base = 3 + 4 * k;  // mean column
    const std::string l = LuxText(luxes[k]);
    const double dodge =
        luxes.size() > 1 ? (static_cast<double>(k) / (luxes.size() - 1) - 0.5) * group_width : 0;
    const std::string x = "($1" + std::string(dodge < 0 ? "" : "+") + ExactNumber(dodge) + ")";
    gp << "  '" << id << ".dat' using " << x << ":" << base << ":" << base + 1
       << " with yerrorbars pt " << filled[k % filled.size()] << " ps 1.1 " << SeriesLineColour(k)
       << " title '" << l << " lx (ours, mean ± sd)', \\\n"
       << "  '" << id << ".dat' using " << x << ":" << base + 3 << " with points pt "
       << open[k % open.size()] << " ps 1.6 lw 1.5 " << SeriesLineColour(k) << " title '" << l
       << " lx (paper)', \\\n";
  }
  gp << "  threshold with lines dt 3 lc rgb 'black' title 'recognition threshold'\n";

  Figure f;
  f.id = id;
  const int number = PaperTableNumber(light);
  f.title = (number == 1   ? "Fig. 10"
             : number == 2 ? "Fig. 11"
                           : "Figure") +
            std::string(": fitness per cloth, ") + light + " light";
  f.caption =
      "Mean ± sd over trials of the best fitness for each cloth (filled markers with bars), "
      "the paper's value at the same place (open marker of the same shape); one colour and shape per lux "
      "(Okabe-Ito palette, colour-blind safe), grouped by cloth. Setting " +
      setting + ".";
  f.data = text;
  f.script = gp.str();
  f.width = 1000;
  return f;
}

}  // namespace

int PaperTableNumber(const std::string& light_source) {
  if (SameLight(light_source, "fluorescent")) return 1;
  if (SameLight(light_source, "led")) return 2;
  return 0;
}

Section BuildFitnessSection(const ReportContext& c) {
  Section s("fitness", "Tables 1 and 2, Figs. 10 and 11: best fitness per cloth and illuminance");
  const auto& trials = c.run->trials;
  if (trials.empty()) {
    s.Add(Paragraph{"No finished trials in this run."});
    return s;
  }
  const auto settings = Settings(trials);
  for (const auto& setting : settings) {
    const auto selected =
        Select(trials, [&](const TrialRecord& t) { return t.setting == setting; });
    const auto cells = FitnessCells(selected, c.recognition_threshold);
    const std::string suffix = settings.size() > 1 ? "_" + FileStem(setting) : "";
    std::vector<TrialRecord> copies;
    for (const auto* t : selected) copies.push_back(*t);
    for (const auto& light : LightSources(copies)) {
      const std::string stem = FileStem(light) + suffix;
      s.Add(WideTable(c, setting, light, cells, "fitness_wide_" + stem));
      s.Add(FitnessFigure(c, setting, light, cells, "fitness_per_cloth_" + stem));
    }
    s.Add(LongTable(c, setting, cells, "fitness" + suffix));
  }
  return s;
}

}  // namespace photomodel
