#include "engine/sheet_value.h"

#include <array>
#include <cstdint>

#include "engine/hue.h"

namespace photomodel {

std::optional<double> SheetValue(const cv::Mat& hue, const cv::Mat& tone, int background_tenths, int threshold_tenths,
                                 double min_chroma) {
  CV_Assert(hue.type() == CV_16S && tone.type() == CV_8UC2 && hue.size() == tone.size());
  std::array<int64_t, 256> count{};
  int64_t n = 0;
  for (int r = 0; r < hue.rows; ++r) {
    const int16_t* h = hue.ptr<int16_t>(r);
    const uint8_t* t = tone.ptr<uint8_t>(r);
    for (int c = 0; c < hue.cols; ++c) {
      const uint8_t chroma = t[2 * c + 1];
      if (h[c] == kNoHue || chroma == kNoToneChroma || IsAchromaticTone(chroma, min_chroma) ||
          CircularDifferenceTenths(h[c], background_tenths) > threshold_tenths)
        continue;
      ++count[t[2 * c]];
      ++n;
    }
  }
  if (n == 0 || 100 * n < static_cast<int64_t>(hue.total())) return std::nullopt;
  int64_t seen = 0;
  for (int v = 0; v < 256; ++v)
    if ((seen += count[v]) * 2 >= n) return v / 255.0;
  return std::nullopt;
}

}  // namespace photomodel
