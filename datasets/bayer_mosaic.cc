#include "datasets/bayer_mosaic.h"

#include <opencv2/imgproc.hpp>

namespace photomodel {

std::string ToString(BayerDemosaic method) {
  switch (method) {
    case BayerDemosaic::kNone:
      return "none";
    case BayerDemosaic::kBilinear:
      return "bilinear";
    case BayerDemosaic::kEdgeAware:
      return "edge_aware";
  }
  return "none";
}

cv::Mat DemosaicRggb(const cv::Mat& mosaic, BayerDemosaic method) {
  CV_Assert(mosaic.type() == CV_32FC1 && method != BayerDemosaic::kNone);
  cv::Mat sixteen;
  mosaic.convertTo(sixteen, CV_16U, 65535.0);
  // OpenCV names a pattern by the second row's second and third pixels: an RGGB mosaic (R at
  // row 0, column 0) is its "BG" (checked by tests/datasets/bayer_mosaic_test.cc).
  const int code = method == BayerDemosaic::kEdgeAware ? cv::COLOR_BayerBG2RGB_EA : cv::COLOR_BayerBG2RGB;
  cv::Mat rgb16, rgb;
  cv::demosaicing(sixteen, rgb16, code);
  rgb16.convertTo(rgb, CV_32FC3, 1.0 / 65535.0);
  return rgb;
}

}  // namespace photomodel
