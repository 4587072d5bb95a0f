// How far a simulated lab's table is from the measured one, over the cells both have: the RMS of
// the differences (what the fit minimises) and Pearson's r (whether the pattern over cloths,
// light sources and lux is there, whatever the offset).
#pragma once

#include <cstddef>

#include "engine/json_reader.h"
#include "reports/fitness_cells.h"

namespace photomodel {

struct TableDistance {
  size_t cells = 0;
  double rms = 0;       // sqrt(mean((simulated - measured)^2))
  double pearson = 0;   // NaN when a side is constant or fewer than 2 cells
  double mean_simulated = 0, mean_measured = 0;
};

// Over the cells of `simulated` found in `measured` (light compared case-insensitively).
TableDistance Distance(const FitnessGrid& simulated, const FitnessGrid& measured);
Json TableDistanceToJson(const TableDistance& d);
// "RMS 0.214, Pearson r 0.41 over 72 cells (mean 0.93 simulated, 0.79 measured)"
std::string DescribeDistance(const TableDistance& d);

}  // namespace photomodel
