// How far a simulated lab's table is from the measured one, over the cells both have: the RMS of
// the differences, the cloth-centred RMS (the same after each cloth's own mean difference is taken
// out: a cloth's level is its reflectance, not a lab parameter; docs/lab_fit.md "The distance")
// and Pearson's r (whether the pattern over cloths, light sources and lux is there, whatever the
// offset). Either RMS can be what the fit minimises (--distance).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>

#include "engine/json_reader.h"
#include "reports/fitness_cells.h"

namespace photomodel {

enum class DistanceKind {
  kPlain,         // RMS of (simulated - measured)
  kClothCentred,  // RMS of (simulated - measured - the cloth's offset)
};
// "plain" / "cloth-centred" (the --distance values) and back; nullopt for anything else.
std::string DistanceKindName(DistanceKind kind);
std::optional<DistanceKind> ParseDistanceKind(const std::string& name);
// What is minimised under `kind`, in words (the summary and the preset's provenance).
std::string DistanceKindText(DistanceKind kind);

// Per cloth, its mean residual (simulated - measured) over the cells given minus the mean residual
// of all of them: the part of the difference that is the cloth's own level. Cell-weighted, so
// the offsets sum to 0 over the cells they were estimated on and the global mean residual (the
// absolute level) stays in the centred residuals.
using ClothOffsets = std::map<std::string, double>;
ClothOffsets EstimateClothOffsets(const FitnessGrid& simulated, const FitnessGrid& measured);

struct TableDistance {
  size_t cells = 0;
  double rms = 0;           // sqrt(mean((simulated - measured)^2))
  double centred_rms = 0;   // sqrt(mean((simulated - measured - offset[cloth])^2))
  double pearson = 0;       // NaN when a side is constant or fewer than 2 cells
  double mean_simulated = 0, mean_measured = 0;

  double Of(DistanceKind kind) const { return kind == DistanceKind::kPlain ? rms : centred_rms; }
};

// Over the cells of `simulated` found in `measured` (light compared case-insensitively). The
// centred RMS subtracts `offsets` as given (a cloth without one: 0), so offsets estimated on the
// fit cells are applied unchanged to the held-out ones.
TableDistance Distance(const FitnessGrid& simulated, const FitnessGrid& measured,
                       const ClothOffsets& offsets = {});

// The values of `prediction` at the cells of `cells`, in their order (cells it lacks left out).
FitnessGrid CellsOf(const FitnessGrid& prediction, const FitnessGrid& cells);

// A prediction scored on a split: the cloth offsets estimated on the fit cells, then the fit, the
// held-out and all cells measured with them.
struct SplitDistance {
  ClothOffsets offsets;
  TableDistance fit, held_out, all;
};
SplitDistance DistanceOnSplit(const FitnessGrid& prediction, const FitnessGrid& fit_cells,
                              const FitnessGrid& held_out_cells);

Json TableDistanceToJson(const TableDistance& d);
Json ClothOffsetsToJson(const ClothOffsets& offsets);
// "RMS 0.214 (cloth-centred 0.120), Pearson r 0.41 over 72 cells (mean 0.93 simulated, 0.79
// measured)"
std::string DescribeDistance(const TableDistance& d);

}  // namespace photomodel
