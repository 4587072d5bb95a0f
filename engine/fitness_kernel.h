// The fitness hot loop: project model points with a plane-to-image homography, look up packed
// per-pixel codes, count votes. SIMD with run-time dispatch (Google Highway picks the best
// instruction set of the machine it runs on), bit-identical to the scalar reference: float
// arithmetic in the same order, no fused multiply-add (-ffp-contract=off), IEEE division.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace photomodel {

// Packed per-pixel code, 16 bits so both cameras' tables stay in a core's L2 cache: bits 0-11 hue
// in tenths (0..3599), bit 12 valid hue, bit 13 "like the background" for S_in (Eq. 3), bit 14
// "like the background" for S_out (Eq. 4). Bit 15 marks an achromatic pixel (only for models with
// achromatic points, docs/fitness.md): its hue is not valid, and bits 0-11 hold its tone code
// (ToneCode) instead.
using PixelCode = uint16_t;
inline constexpr uint32_t kCodeHueMask = 0xFFF;
inline constexpr uint32_t kCodeValidBit = 1u << 12;
inline constexpr uint32_t kCodeInBackgroundBit = 1u << 13;
inline constexpr uint32_t kCodeOutBackgroundBit = 1u << 14;
inline constexpr uint32_t kCodeAchromaticBit = 1u << 15;

// A model point without hue: farther than any threshold (at most half a turn, 1800) from every
// 12-bit image hue, also through the kernel's wrap-around (taken as an unsigned minimum).
inline constexpr int32_t kNoModelHue = 1 << 20;

// A model point that is not achromatic: farther than any tone threshold from every 12-bit tone code.
inline constexpr int32_t kNoModelTone = 1 << 20;

inline constexpr size_t kCodePadding = 1;
// Point arrays are padded to a multiple of this with NaN coordinates (never inside).
inline constexpr size_t kKernelPadding = 64;

// Model plane to pixel-lookup coordinates: (c w, r w, w) = H (x, y, 1) with c = u + 0.5 and
// r = v + 0.5, the half-pixel shift folded into H, so the nearest pixel is (floor c, floor r).
struct PlaneHomography {
  float h[9];  // row-major
};

struct KernelInput {
  const float* in_x = nullptr;
  const float* in_y = nullptr;
  const int32_t* in_hue = nullptr;  // tenths, or kNoModelHue
  size_t in_padded = 0;
  const float* out_x = nullptr;
  const float* out_y = nullptr;
  size_t out_padded = 0;
  PlaneHomography homography;
  int width = 0, height = 0;
  // width * height codes plus kCodePadding: the kernel reads 32 bits at each code's offset.
  const PixelCode* codes = nullptr;
  int32_t threshold_match = 0;      // tenths
  // Models with achromatic points: each S_in point's tone code (kNoModelTone when it votes by its
  // hue) and the largest tone difference that matches. Null: the paper's kernel, hue alone.
  const int32_t* in_tone = nullptr;
  int32_t threshold_tone = 0;
};

struct KernelCounts {
  int64_t inside_in = 0, match = 0, background_in = 0, inside_out = 0, background_out = 0;
};

void CountVotes(const KernelInput& input, KernelCounts* counts);
// Name of the instruction set CountVotes dispatches to on this machine (e.g. "AVX3", "AVX2").
const char* FitnessKernelTarget();

// For tests and benchmarks: the instruction sets this build has kernels for and this machine
// runs, and forcing one of them (0 restores the automatic choice).
std::vector<int64_t> AvailableKernelTargets();
void ForceKernelTarget(int64_t target);
const char* KernelTargetName(int64_t target);

// The same arithmetic for one point: shared by the reference so pixels agree bit for bit.
inline bool ProjectToPixel(const PlaneHomography& hom, float x, float y, int width, int height,
                           int* column, int* row) {
  const float* h = hom.h;
  const float w = h[6] * x + h[7] * y + h[8];
  const float inv_w = 1.0f / w;  // one division for both coordinates
  const float c = (h[0] * x + h[1] * y + h[2]) * inv_w;
  const float r = (h[3] * x + h[4] * y + h[5]) * inv_w;
  // For t >= 0 truncation is the floor, and floor(t) lies in [0, n) exactly when t does, so this
  // equals the kernel's floor-then-compare. NaN fails every comparison, so padding points are
  // never inside.
  if (!(w > 0.0f && c >= 0.0f && c < static_cast<float>(width) && r >= 0.0f &&
        r < static_cast<float>(height)))
    return false;
  *column = static_cast<int>(c);
  *row = static_cast<int>(r);
  return true;
}

}  // namespace photomodel
