// Hue images and circular hue arithmetic.
//
// Scale: hue is computed as the HSV hue angle in degrees [0, 360) and stored quantised to tenths of
// a degree in a CV_16S image (0..3599). Pixels whose hue is meaningless can be marked kNoHue, which
// matches neither a model hue nor the background (see HueOptions). Thresholds given on other
// scales (OpenCV's 0-180, a byte's 0-255) are converted with HueScale; see docs/fitness.md.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace photomodel {

inline constexpr int16_t kNoHue = -1;           // achromatic pixel (when marking is enabled)
inline constexpr int kHueTenthsPerTurn = 3600;  // storage unit: 0.1 degree

// The scale on which hue thresholds (Eq. (3)-(4): 30, 30, 20) and the model's hue threshold are read.
enum class HueScale {
  kDegrees360,  // 0-360: the thresholds are degrees (default; DESIGN.md's circular difference)
  kOpenCv180,   // 0-180: OpenCV's 8-bit hue; a threshold of 30 means 60 degrees
  kByte256,     // 0-256: a full-range byte hue; a threshold of 30 means 42.2 degrees
};
std::string ToString(HueScale scale);
HueScale HueScaleFromString(const std::string& name, const std::string& where);
// Degrees per unit of the scale.
double DegreesPerUnit(HueScale scale);

// What to do with pixels whose saturation or value is too low for hue to mean anything.
enum class AchromaticPolicy {
  kKeep,  // use the computed hue anyway (0 for exact greys, as OpenCV does): paper-faithful default
  kMark,  // mark them kNoHue: they never vote as cloth nor as background
};
std::string ToString(AchromaticPolicy policy);
AchromaticPolicy AchromaticPolicyFromString(const std::string& name, const std::string& where);

struct HueOptions {
  AchromaticPolicy achromatic = AchromaticPolicy::kKeep;
  double min_saturation = 0.08;  // HSV saturation (0-1) below which a pixel is achromatic (kMark)
  double min_value = 0.08;       // HSV value (0-1) below which a pixel is achromatic (kMark)
  void Validate(const std::string& where) const;
};

// Hue in degrees [0, 360) of one RGB colour with components in [0, 1]; 0 for greys.
double HueDegrees(double r, double g, double b);

// RGB (CV_8UC3 in R, G, B channel order) -> CV_16S hue in tenths of a degree (or kNoHue).
cv::Mat ComputeHueImage(const cv::Mat& rgb, const HueOptions& options = {});

// The tone of each pixel, beside its hue: HSV value V = max(R, G, B) and chroma C = max - min
// (HSV saturation is C / V), 0-255 each, in a CV_8UC2 image ([0] value, [1] chroma). Hue is a
// ratio of channel differences to C, so its noise grows as 1 / C: C says whether a pixel's hue
// means anything, V what an achromatic (black, grey, white) pixel looks like (docs/fitness.md,
// "Achromatic points"). A pixel without data (the undistorted border) has chroma kNoToneChroma
// and value 0, which no real pixel has (C <= V).
inline constexpr uint8_t kNoToneChroma = 255;
cv::Mat ComputeToneImage(const cv::Mat& rgb);
// Whether a tone's chroma (0-255; kNoToneChroma never) lies below `min_chroma` (0-1 of full scale).
inline bool IsAchromaticTone(int chroma, double min_chroma) {
  return chroma != kNoToneChroma && chroma < min_chroma * 255.0;
}

// d(a, b) = min(|a - b|, 360 - |a - b|) in degrees, for a, b in [0, 360).
double CircularDifferenceDeg(double a, double b);
// The same on tenths of a degree.
inline int CircularDifferenceTenths(int a, int b) {
  const int d = a > b ? a - b : b - a;
  return d > kHueTenthsPerTurn / 2 ? kHueTenthsPerTurn - d : d;
}
// Mean of angles on the circle (degrees, result in [0, 360)); returns NaN for an empty set or when
// the angles cancel (resultant length ~ 0).
double CircularMeanDeg(const std::vector<double>& angles_deg);
// Circular mean of a hue image's valid pixels (optionally within a CV_8U mask).
double CircularMeanHueDeg(const cv::Mat& hue_tenths, const cv::Mat& mask = cv::Mat());

}  // namespace photomodel
