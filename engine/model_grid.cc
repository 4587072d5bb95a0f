#include "engine/model_grid.h"

#include <algorithm>
#include <cmath>

#include "engine/rng.h"

namespace photomodel {

double ModelGridCellPx(int inner_area_px, const ModelOptions& options) {
  if (options.grid_points <= 0) return options.sampling_step_px;
  return std::max(1.0, std::sqrt(static_cast<double>(inner_area_px) / options.grid_points));
}

std::vector<cv::Point> ModelGridPixels(cv::Size size, int inner_area_px,
                                       const ModelOptions& options) {
  const double cell = ModelGridCellPx(inner_area_px, options);
  // Cell i spans pixels [floor(i cell), floor((i + 1) cell)): with an integer cell every cell has
  // its width, and the paper's grid point is its centre pixel.
  auto bounds = [cell](int i) {
    return std::pair<int, int>(static_cast<int>(std::floor(i * cell)),
                               static_cast<int>(std::floor((i + 1) * cell)));
  };
  std::vector<cv::Point> pixels;
  for (int iy = 0; bounds(iy).first < size.height; ++iy) {
    const auto [y0, y1] = bounds(iy);
    for (int ix = 0; bounds(ix).first < size.width; ++ix) {
      const auto [x0, x1] = bounds(ix);
      int x = x0 + (x1 - x0) / 2, y = y0 + (y1 - y0) / 2;
      if (options.stratified_grid) {
        // One fixed draw per cell: where in its cell a point lies no longer repeats from cell to
        // cell, so the points do not all sit at one phase of a frame's pixel grid.
        uint64_t state = options.grid_seed * 0x9E3779B97F4A7C15ull ^
                         (static_cast<uint64_t>(iy) << 32 | static_cast<uint64_t>(ix));
        const uint64_t draw = SplitMix64(state);
        x = x0 + static_cast<int>((draw & 0xFFFFFFFFu) % static_cast<uint64_t>(x1 - x0));
        y = y0 + static_cast<int>((draw >> 32) % static_cast<uint64_t>(y1 - y0));
      }
      if (x < size.width && y < size.height) pixels.emplace_back(x, y);
    }
  }
  return pixels;
}

}  // namespace photomodel
