// The held-out split of a measured table: a cell is fitted when its light source, lux level and
// cloth are all among the fit part's (an empty list: all); the rest is predicted and scored.
// Default (docs/lab_fit.md): both light sources at 100, 700 and 1300 lx, every cloth; 400 and
// 1000 lx held out. Fluorescent alone would leave every LED-only parameter (the LED's spectrum)
// without data.
#pragma once

#include <string>
#include <vector>

#include "reports/fitness_cells.h"

namespace photomodel {

struct CellSplit {
  std::vector<std::string> fit_lights;  // compared case-insensitively ("LED" == "led")
  std::vector<double> fit_lux{100, 700, 1300};
  std::vector<std::string> fit_cloths;

  bool Fitted(const GridValue& cell) const;
  std::string Describe() const;  // "light sources all; lux 100, 700, 1300; cloths all"
};

struct SplitCells {
  FitnessGrid fit, held_out;
};

// InputError (naming `where` and the split) when either part would be empty, or when a listed
// light, lux or cloth is not in the table (a typo would silently fit on nothing of it).
SplitCells SplitTable(const FitnessGrid& table, const CellSplit& split, const std::string& where);

}  // namespace photomodel
