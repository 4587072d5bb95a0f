// A Bayer colour filter array on the simulated sensor: each photosite sees one of R, G, B (RGGB:
// R at even rows and columns, B at odd rows and columns, G elsewhere), gets its own shot and read
// noise, and the missing two colours of every pixel are interpolated (demosaiced) as a camera's
// processor does. Demosaicing mixes neighbouring photosites, so it changes the noise of hue (the
// issue 15 measurement: +0.04 to +0.08 in F, like a chroma low-pass).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace photomodel {

enum class BayerDemosaic {
  kNone,       // no mosaic: every pixel has all three colours (the default)
  kBilinear,   // OpenCV's bilinear interpolation
  kEdgeAware,  // OpenCV's edge-aware interpolation (interpolates along edges, not across)
};
std::string ToString(BayerDemosaic method);

// The filter colour (0 R, 1 G, 2 B) of the photosite at column x, row y of an RGGB mosaic.
inline int RggbChannel(int x, int y) {
  return (y & 1) == 0 ? ((x & 1) == 0 ? 0 : 1) : ((x & 1) == 0 ? 1 : 2);
}

// A linear RGGB mosaic (CV_32FC1, 0 .. 1 of full scale) -> linear camera RGB (CV_32FC3), through
// 16 bits (OpenCV demosaics 8- and 16-bit images; 1/65535 of full scale is far below the noise).
cv::Mat DemosaicRggb(const cv::Mat& mosaic, BayerDemosaic method);

}  // namespace photomodel
