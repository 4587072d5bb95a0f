// Where a photo-model's grid points lie in the model image: the paper's regular grid, or (not the
// paper's) a stratified one, one pixel drawn at random in each cell, and a cell size chosen for a
// number of S_in points (docs/fitness.md, "The model grid").
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "engine/photo_model.h"

namespace photomodel {

// The grid's cell side in pixels: sampling_step_px, or with grid_points > 0 the side at which
// about grid_points cells fall in `inner_area_px` pixels of S_in (at least 1).
double ModelGridCellPx(int inner_area_px, const ModelOptions& options);

// The grid's pixels over an image of `size`, row by row. Cells are anchored at the image origin,
// so the same images and options always give the same pixels.
std::vector<cv::Point> ModelGridPixels(cv::Size size, int inner_area_px,
                                       const ModelOptions& options);

}  // namespace photomodel
