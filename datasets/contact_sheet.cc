#include "datasets/contact_sheet.h"

#include <opencv2/imgproc.hpp>

#include "datasets/dataset_manifest.h"

namespace photomodel {

cv::Mat MakeContactSheet(FrameSource& source, const std::vector<std::string>& cloths,
                         const std::vector<Condition>& conditions, int tile_width) {
  const int tile_height = tile_width * 3 / 4, label_width = 70, header = 28, gap = 4;
  const int cols = static_cast<int>(conditions.size()), rows = static_cast<int>(cloths.size());
  cv::Mat sheet(header + rows * (tile_height + gap), label_width + cols * (tile_width + gap),
                CV_8UC3, cv::Scalar(255, 255, 255));
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  for (int c = 0; c < cols; ++c) {
    const std::string text = conditions[c].light_source + " " + LuxLabel(conditions[c].lux) + " lx";
    cv::putText(sheet, text, cv::Point(label_width + c * (tile_width + gap) + 6, header - 9), font,
                0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (int r = 0; r < rows; ++r) {
    const int y = header + r * (tile_height + gap);
    cv::putText(sheet, cloths[r], cv::Point(6, y + tile_height / 2 + 5), font, 0.55,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    for (int c = 0; c < cols; ++c) {
      const StereoFrame frame = source.LoadFrame(FrameKey{cloths[r], conditions[c], 0});
      cv::Mat tile;
      cv::resize(frame.left_rgb, tile, cv::Size(tile_width, tile_height), 0, 0, cv::INTER_AREA);
      tile.copyTo(
          sheet(cv::Rect(label_width + c * (tile_width + gap), y, tile_width, tile_height)));
    }
  }
  return sheet;
}

}  // namespace photomodel
