#include "engine/sheet_value.h"

#include <array>
#include <cstdint>

#include "engine/hue.h"

namespace photomodel {

std::optional<double> SheetValue(const cv::Mat& hue, const cv::Mat& tone, int background_tenths, int threshold_tenths,
                                 double min_chroma) {
  CV_Assert(hue.type() == CV_16S && tone.type() == CV_8UC2 && hue.size() == tone.size());
  // Per-pixel tests as tables (a pass over every pixel of both images, per frame and model):
  // whether a hue (index h + 1, so kNoHue is 0) is the sheet's, whether a chroma is a colour's.
  std::array<bool, kHueTenthsPerTurn + 1> sheet_hue{};
  for (int h = 0; h < kHueTenthsPerTurn; ++h)
    sheet_hue[h + 1] = CircularDifferenceTenths(h, background_tenths) <= threshold_tenths;
  std::array<bool, 256> chromatic{};
  for (int c = 0; c < 256; ++c)
    chromatic[c] = c != kNoToneChroma && !IsAchromaticTone(c, min_chroma);
  // Four histograms, by column: neighbouring sheet pixels mostly share a value, and counting them
  // all into one bin makes each increment wait for the last.
  std::array<std::array<int32_t, 256>, 4> counts{};
  for (int r = 0; r < hue.rows; ++r) {
    const int16_t* h = hue.ptr<int16_t>(r);
    const uint8_t* t = tone.ptr<uint8_t>(r);
    for (int c = 0; c < hue.cols; ++c) {
      const unsigned index = static_cast<unsigned>(h[c] + 1);
      const bool sheet =
          index <= static_cast<unsigned>(kHueTenthsPerTurn)
              ? sheet_hue[index]
              : CircularDifferenceTenths(h[c], background_tenths) <= threshold_tenths;
      counts[c & 3][t[2 * c]] += static_cast<int32_t>(sheet && chromatic[t[2 * c + 1]]);
    }
  }
  std::array<int64_t, 256> count{};
  int64_t n = 0;
  for (int v = 0; v < 256; ++v) {
    for (const auto& part : counts) count[v] += part[v];
    n += count[v];
  }
  if (n == 0 || 100 * n < static_cast<int64_t>(hue.total())) return std::nullopt;
  int64_t seen = 0;
  for (int v = 0; v < 256; ++v)
    if ((seen += count[v]) * 2 >= n) return v / 255.0;
  return std::nullopt;
}

}  // namespace photomodel
