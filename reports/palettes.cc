#include "reports/palettes.h"

#include <array>

namespace photomodel {
namespace {

constexpr std::array<const char*, kSeriesColours> kOkabeIto = {"#E69F00", "#56B4E9", "#009E73", "#0072B2",
                                                  "#D55E00", "#CC79A7", "#000000", "#F0E442"};
constexpr std::array<const char*, 9> kViridis = {"#440154", "#472D7B", "#3B528B",
                                                 "#2C728E", "#21908C", "#27AD81",
                                                 "#5DC863", "#AADC32", "#FDE725"};

}  // namespace

std::string SeriesColour(size_t k) { return kOkabeIto[k % kOkabeIto.size()]; }

std::string SeriesLineColour(size_t k) { return "lc rgb '" + SeriesColour(k) + "'"; }

std::string ViridisPaletteCommand() {
  std::string command = "set palette defined (";
  for (size_t i = 0; i < kViridis.size(); ++i)
    command += (i ? ", " : "") + std::to_string(i) + " '" + kViridis[i] + "'";
  return command + ")\n";
}

}  // namespace photomodel
