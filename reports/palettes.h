// Colours of the report's figures, chosen to stay readable for colour-blind readers and in
// greyscale print.
//   - Series (methods, light sources, lux levels): the Okabe-Ito palette (M. Okabe, K. Ito,
//     "Color Universal Design", 2008; https://jfly.uni-koeln.de/color/), eight colours that people
//     with any of the common colour-vision deficiencies tell apart.
//   - Heat maps: viridis (S. van der Walt, N. Smith, matplotlib 2.0, 2015), perceptually uniform
//     and monotone in lightness; its nine stops as R's viridisLite::viridis(9) lists them.
#pragma once

#include <cstddef>
#include <string>

namespace photomodel {

// How many series colours there are before they repeat: figures draw at most this many series.
constexpr size_t kSeriesColours = 8;

// The k-th series colour ("#E69F00", ...), cycling through the eight Okabe-Ito colours: orange,
// sky blue, bluish green, blue, vermillion, reddish purple, black, then yellow (last: it is faint
// on white).
std::string SeriesColour(size_t k);
// "lc rgb '#E69F00'" for gnuplot.
std::string SeriesLineColour(size_t k);

// "set palette defined (...)\n": viridis for gnuplot's `with image` and `pm3d`.
std::string ViridisPaletteCommand();

}  // namespace photomodel
