// The continuous fitness's hot loop (docs/fitness.md, "The continuous fitness"): each model point
// votes with the bilinear blend of the soft votes of the four pixels around its projection, so F
// changes smoothly with the pose instead of in whole-pixel steps. SIMD with run-time dispatch like
// fitness_kernel.cc; the per-pixel arithmetic is shared with the scalar reference below, operation
// for operation, so the two differ only in the order the votes are summed (float lanes here,
// double in the reference).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/fitness_kernel.h"

namespace photomodel {

// The smooth step that replaces a hard threshold t on a hue distance d (both in tenths): 1 up to
// t - w, 0 from t + w, and s^2 (3 - 2 s) with s = (t + w - d) / 2w between (C1-continuous, 1/2 at
// d = t).
struct SoftThreshold {
  float upper = 0;     // t + w
  float inv_span = 0;  // 1 / 2w
};

struct SoftVoteParams {
  SoftThreshold match, in_background, out_background;
  SoftThreshold tone;  // an achromatic point's tone match (tone codes), for models that have them
  int32_t background_hue = 0;  // H_B, tenths
  // The votes of Eq. (3)-(4), and the differences the blends use, rounded to float once.
  float in_other = 0, in_background_minus_other = 0, in_match = 0, in_match_minus_other = 0;
  float out_other = 0, out_background_minus_other = 0;
};

inline float SoftStep(float distance, const SoftThreshold& t) {
  const float s = std::min(std::max((t.upper - distance) * t.inv_span, 0.0f), 1.0f);
  return s * s * (3.0f - 2.0f * s);
}

// Circular hue distance in tenths as the kernel computes it: |a - b| and 3600 - |a - b| compared
// unsigned, so a model point without hue (kNoModelHue) stays far from every image hue.
inline float KernelHueDistance(int32_t image_hue, int32_t model_hue) {
  const int32_t d = std::abs(image_hue - model_hue);
  return static_cast<float>(static_cast<int32_t>(
      std::min(static_cast<uint32_t>(d), static_cast<uint32_t>(3600 - d))));
}

// Tone distance as the kernel computes it: linear, |a - b| (kNoModelTone stays far from every code).
inline float KernelToneDistance(int32_t image_tone, int32_t model_tone) {
  return static_cast<float>(std::abs(image_tone - model_tone));
}

// Soft vote of one pixel code for an S_in point with hue `model_hue` (tenths or kNoModelHue) and
// tone `model_tone` (a tone code, or kNoModelTone for a point that votes by its hue). An
// achromatic pixel (no valid hue) votes V_o blended toward V_m by the soft tone match.
inline float InnerPixelVote(PixelCode code, int32_t model_hue, int32_t model_tone, const SoftVoteParams& p) {
  if (!(code & kCodeValidBit)) {
    if (!(code & kCodeAchromaticBit)) return p.in_other;
    const float k_tone = SoftStep(KernelToneDistance(static_cast<int32_t>(code & kCodeHueMask), model_tone), p.tone);
    return p.in_other + k_tone * p.in_match_minus_other;
  }
  const int32_t hue = static_cast<int32_t>(code & kCodeHueMask);
  const float k_background = SoftStep(KernelHueDistance(hue, p.background_hue), p.in_background);
  const float k_match = SoftStep(KernelHueDistance(hue, model_hue), p.match);
  const float v = p.in_other + k_background * p.in_background_minus_other;
  return v + k_match * (p.in_match - v);
}

// Soft vote of one pixel code for an S_out point.
inline float OuterPixelVote(PixelCode code, const SoftVoteParams& p) {
  if (!(code & kCodeValidBit)) return p.out_other;
  const int32_t hue = static_cast<int32_t>(code & kCodeHueMask);
  return p.out_other + SoftStep(KernelHueDistance(hue, p.background_hue), p.out_background) *
                           p.out_background_minus_other;
}

// Where a lookup coordinate (c, r) = pixel centre + 0.5, as PlaneHomography gives it, samples: the
// top-left pixel of the four around it and the blend weights toward the right and lower ones. The
// coordinate is clamped to the outermost pixel centres, so points on the image's rim blend the
// edge pixels (the image needs at least 2 x 2 pixels).
struct BilinearSample {
  int column = 0, row = 0;
  float fx = 0, fy = 0;
};
inline BilinearSample BilinearAt(float c, float r, int width, int height) {
  const float u = std::min(std::max(c - 0.5f, 0.0f), static_cast<float>(width - 1));
  const float v = std::min(std::max(r - 0.5f, 0.0f), static_cast<float>(height - 1));
  const float column = std::min(std::floor(u), static_cast<float>(width - 2));
  const float row = std::min(std::floor(v), static_cast<float>(height - 2));
  return BilinearSample{static_cast<int>(column), static_cast<int>(row), u - column, v - row};
}

// The blend of the four pixels' votes, in the kernel's order.
inline float BilinearBlend(float v00, float v01, float v10, float v11, float fx, float fy) {
  const float gx = 1.0f - fx, gy = 1.0f - fy;
  const float top = gx * v00 + fx * v01;
  const float bottom = gx * v10 + fx * v11;
  return gy * top + fy * bottom;
}

// The projection's lookup coordinates, the arithmetic of ProjectToPixel; false when the point is
// outside the image or behind the camera (the paper fitness's test, so both count the same points).
inline bool ProjectToLookup(const PlaneHomography& hom, float x, float y, int width, int height, float* c,
                            float* r) {
  const float* h = hom.h;
  const float w = h[6] * x + h[7] * y + h[8];
  const float inv_w = 1.0f / w;
  *c = (h[0] * x + h[1] * y + h[2]) * inv_w;
  *r = (h[3] * x + h[4] * y + h[5]) * inv_w;
  return w > 0.0f && *c >= 0.0f && *c < static_cast<float>(width) && *r >= 0.0f &&
         *r < static_cast<float>(height);
}

struct ContinuousKernelInput {
  const float* in_x = nullptr;
  const float* in_y = nullptr;
  const int32_t* in_hue = nullptr;
  // Tone codes of the S_in points (kNoModelTone for those voting by hue); null when the model has
  // no achromatic points and the codes no achromatic pixels: the kernel skips the tone votes.
  const int32_t* in_tone = nullptr;
  size_t in_count = 0;  // a multiple of kKernelPadding (points past the model's are NaN)
  const float* out_x = nullptr;
  const float* out_y = nullptr;
  size_t out_count = 0;
  PlaneHomography homography;
  int width = 0, height = 0;  // at least 2 x 2
  const PixelCode* codes = nullptr;
  SoftVoteParams params;
};

struct ContinuousKernelSums {
  int64_t inside_in = 0, inside_out = 0;
  double votes_in = 0, votes_out = 0;  // over the points inside the image
};

void SumSoftVotes(const ContinuousKernelInput& input, ContinuousKernelSums* sums);

}  // namespace photomodel
