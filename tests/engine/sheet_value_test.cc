// The sheet's value (engine/sheet_value.h) against a plain sort-based median over the same pixels,
// on random hue and tone images with every kind of pixel: no hue, no tone data, achromatic, the
// sheet's hue, other hues and hues outside one turn.
#include "engine/sheet_value.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "engine/hue.h"
#include "engine/rng.h"

namespace photomodel {
namespace {

std::optional<double> ReferenceSheetValue(const cv::Mat& hue, const cv::Mat& tone,
                                          int background_tenths, int threshold_tenths,
                                          double min_chroma) {
  std::vector<int> values;
  for (int r = 0; r < hue.rows; ++r)
    for (int c = 0; c < hue.cols; ++c) {
      const int h = hue.at<int16_t>(r, c);
      const cv::Vec2b t = tone.at<cv::Vec2b>(r, c);
      if (h == kNoHue || t[1] == kNoToneChroma || t[1] < min_chroma * 255.0) continue;
      if (CircularDifferenceTenths(h, background_tenths) > threshold_tenths) continue;
      values.push_back(t[0]);
    }
  if (values.empty() || 100 * values.size() < hue.total()) return std::nullopt;
  std::sort(values.begin(), values.end());
  return values[(values.size() - 1) / 2] / 255.0;
}

TEST(SheetValueTest, EqualsASortedMedianOnRandomImages) {
  Rng rng(7);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int rows = 3 + static_cast<int>(rng.Uniform(0, 40)),
              cols = 5 + static_cast<int>(rng.Uniform(0, 60));
    const int background = static_cast<int>(rng.Uniform(0, kHueTenthsPerTurn));
    const int threshold = 50 + static_cast<int>(rng.Uniform(0, 900));
    const double min_chroma = rng.Uniform(0.02, 0.3);
    const double sheet_share = rng.Uniform(0, 1);
    cv::Mat hue(rows, cols, CV_16S), tone(rows, cols, CV_8UC2);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const double u = rng.Uniform(0, 1);
        int h = static_cast<int>(rng.Uniform(0, kHueTenthsPerTurn));
        if (u < 0.05)
          h = kNoHue;
        else if (u < 0.08)
          h = kHueTenthsPerTurn + static_cast<int>(rng.Uniform(0, 500));  // outside one turn
        else if (u < 0.08 + sheet_share)
          h = (background + static_cast<int>(rng.Uniform(-threshold, threshold)) +
               kHueTenthsPerTurn) %
              kHueTenthsPerTurn;
        hue.at<int16_t>(r, c) = static_cast<int16_t>(h);
        const double w = rng.Uniform(0, 1);
        const int chroma = w < 0.05 ? kNoToneChroma : static_cast<int>(rng.Uniform(0, 255));
        tone.at<cv::Vec2b>(r, c) =
            cv::Vec2b(static_cast<uint8_t>(rng.Uniform(0, 256)), static_cast<uint8_t>(chroma));
      }
    const auto expected = ReferenceSheetValue(hue, tone, background, threshold, min_chroma);
    const auto got = SheetValue(hue, tone, background, threshold, min_chroma);
    ASSERT_EQ(expected.has_value(), got.has_value()) << "trial " << trial;
    if (expected) {
      EXPECT_DOUBLE_EQ(*expected, *got) << "trial " << trial;
      ++compared;
    }
  }
  EXPECT_GT(compared, 20);  // most trials have enough sheet to compare medians
}

}  // namespace
}  // namespace photomodel
