#include "reports/fitness_cells.h"

#include "reports/statistics.h"
#include "reports/trial_groups.h"

namespace photomodel {

std::vector<FitnessCell> FitnessCells(const std::vector<const TrialRecord*>& trials,
                                      double recognition_threshold) {
  std::vector<TrialRecord> copies;
  for (const auto* t : trials) copies.push_back(*t);
  std::vector<FitnessCell> cells;
  for (const auto& light : LightSources(copies))
    for (const auto& cloth : Cloths(copies))
      for (double lux : LuxLevels(copies)) {
        std::vector<double> fitness;
        size_t recognized = 0;
        for (const auto* t : trials) {
          if (t->light_source != light || t->cloth != cloth || !SameLux(t->lux, lux)) continue;
          fitness.push_back(t->fitness);
          if (t->fitness >= recognition_threshold) ++recognized;
        }
        if (fitness.empty()) continue;
        cells.push_back({light, cloth, lux, fitness.size(), recognized, Mean(fitness),
                         SampleSd(fitness), Max(fitness)});
      }
  return cells;
}

FitnessGrid GridOfMeans(const std::vector<FitnessCell>& cells) {
  FitnessGrid g;
  for (const auto& c : cells) g.push_back({c.light_source, c.cloth, c.lux, c.mean});
  return g;
}

FitnessGrid GridOfBest(const std::vector<FitnessCell>& cells) {
  FitnessGrid g;
  for (const auto& c : cells) g.push_back({c.light_source, c.cloth, c.lux, c.best});
  return g;
}

FitnessGrid GridOfPaper(const PaperTables& paper) {
  FitnessGrid g;
  for (const auto& [light, per_lux] : paper.fitness)
    for (const auto& [lux, values] : per_lux)
      for (size_t i = 0; i < values.size() && i < paper.cloths.size(); ++i)
        g.push_back({light, paper.cloths[i], lux, values[i]});
  return g;
}

std::optional<double> GridLookup(const FitnessGrid& grid, const std::string& light,
                                 const std::string& cloth, double lux) {
  for (const auto& v : grid)
    if (SameLight(v.light_source, light) && v.cloth == cloth && SameLux(v.lux, lux)) return v.value;
  return std::nullopt;
}

}  // namespace photomodel
