// The brightness of the background sheet in one image, which achromatic points' values are taken
// relative to (docs/fitness.md, "Achromatic points"): a camera's exposure follows what it sees (a
// large white towel darkens the whole frame), so an absolute HSV value means little from one
// image to the next, while a value relative to the sheet's in the same image stays put.
#pragma once

#include <opencv2/core.hpp>

#include <optional>

namespace photomodel {

// The median HSV value (0-1) of the image's sheet pixels: chromatic (chroma at least
// `min_chroma`, 0-1) and with a hue within `threshold_tenths` of the background's mean hue
// `background_tenths`. `hue` is CV_16S tenths (engine/hue.h), `tone` CV_8UC2 value and chroma
// (ComputeToneImage). Nullopt when fewer than 1 % of the pixels qualify.
std::optional<double> SheetValue(const cv::Mat& hue, const cv::Mat& tone, int background_tenths, int threshold_tenths,
                                 double min_chroma);

}  // namespace photomodel
