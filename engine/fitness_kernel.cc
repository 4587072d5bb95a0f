// Highway's per-target compilation: this file is included once per instruction set.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "engine/fitness_kernel.cc"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "engine/fitness_kernel.h"

HWY_BEFORE_NAMESPACE();
namespace photomodel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#undef PHOTOMODEL_KERNEL_AVX512  // this file is compiled once per target
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
// AVX-512 does in one instruction what the portable path needs several for: conversion with
// rounding down (floor and convert; NaN and out-of-range give 0x80000000), masked unsigned
// compares chained on the mask, and a masked gather with a scale of 2 (the byte offset of a
// 16-bit code) that loads nothing for points outside the image.
#define PHOTOMODEL_KERNEL_AVX512 1
#endif

// Floats that are exact integers in int32 range (pixel indices) to int32. Highway 1.0's
// ConvertTo adds an overflow fix-up of four instructions per vector that these never need.
template <class DI, class VF>
HWY_INLINE hn::Vec<DI> TruncateInRange(DI di, VF v) {
#if HWY_TARGET == HWY_AVX2
  (void)di;
  return hn::Vec<DI>{_mm256_cvttps_epi32(v.raw)};
#elif HWY_TARGET == HWY_SSE4 || HWY_TARGET == HWY_SSSE3
  (void)di;
  return hn::Vec<DI>{_mm_cvttps_epi32(v.raw)};
#else
  return hn::ConvertTo(di, v);
#endif
}

// kTone: S_in points may also match an achromatic pixel by their tone (KernelInput::in_tone); the
// paper's kernel is the instantiation without it.
template <bool kTone>
HWY_INLINE void CountVotesT(const KernelInput& in, KernelCounts* counts) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  using VI = hn::Vec<decltype(di)>;
  using MI = hn::Mask<decltype(di)>;
  const size_t lanes = hn::Lanes(df);
  const float* h = in.homography.h;
  const auto h0 = hn::Set(df, h[0]), h1 = hn::Set(df, h[1]), h2 = hn::Set(df, h[2]);
  const auto h3 = hn::Set(df, h[3]), h4 = hn::Set(df, h[4]), h5 = hn::Set(df, h[5]);
  const auto h6 = hn::Set(df, h[6]), h7 = hn::Set(df, h[7]), h8 = hn::Set(df, h[8]);
  const auto zero_f = hn::Zero(df), one = hn::Set(df, 1.0f);
  static_assert(sizeof(PixelCode) == 2, "the byte offset below is the pixel index times 2");
  // 16-bit codes, read as 32-bit words at their byte offset: the high half (the next pixel's
  // code, or the table's padding) is masked off by every use below.
  const int32_t* codes = reinterpret_cast<const int32_t*>(in.codes);
#if PHOTOMODEL_KERNEL_AVX512
  const __m512i width_i = _mm512_set1_epi32(in.width), height_i = _mm512_set1_epi32(in.height);
#else
  const auto width_f = hn::Set(df, static_cast<float>(in.width));
  const auto height_f = hn::Set(df, static_cast<float>(in.height));
#endif

  // Projects `lanes` points (the arithmetic of ProjectToPixel); sets the inside mask and
  // returns the gathered pixel codes (whatever for points outside, never counted).
  auto project = [&](const float* xs, const float* ys, size_t i, MI* inside) {
    const auto x = hn::LoadU(df, xs + i), y = hn::LoadU(df, ys + i);
    const auto w = hn::Add(hn::Add(hn::Mul(h6, x), hn::Mul(h7, y)), h8);
    const auto inv_w = hn::Div(one, w);
    const auto c = hn::Mul(hn::Add(hn::Add(hn::Mul(h0, x), hn::Mul(h1, y)), h2), inv_w);
    const auto r = hn::Mul(hn::Add(hn::Add(hn::Mul(h3, x), hn::Mul(h4, y)), h5), inv_w);
#if PHOTOMODEL_KERNEL_AVX512
    const __m512i column = _mm512_cvt_roundps_epi32(c.raw, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    const __m512i row = _mm512_cvt_roundps_epi32(r.raw, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    __mmask16 in_image = _mm512_cmp_ps_mask(w.raw, zero_f.raw, _CMP_GT_OQ);
    in_image = _mm512_mask_cmplt_epu32_mask(in_image, column, width_i);
    in_image = _mm512_mask_cmplt_epu32_mask(in_image, row, height_i);
    *inside = MI{in_image};
    const __m512i index = _mm512_add_epi32(_mm512_mullo_epi32(row, width_i), column);
    return VI{_mm512_mask_i32gather_epi32(_mm512_setzero_si512(), in_image, index, codes, 2)};
#else
    const auto column = hn::Floor(c), row = hn::Floor(r);
    const auto in_f = hn::And(hn::And(hn::And(hn::Gt(w, zero_f), hn::Ge(column, zero_f)),
                                      hn::And(hn::Lt(column, width_f), hn::Ge(row, zero_f))),
                              hn::Lt(row, height_f));
    // The pixel index is exact in float below 2^24 pixels (checked by the evaluator).
    const auto index = hn::IfThenElseZero(in_f, hn::Add(hn::Mul(row, width_f), column));
    *inside = hn::RebindMask(di, in_f);
    return hn::GatherOffset(di, codes, hn::ShiftLeft<1>(TruncateInRange(di, index)));
#endif
  };
  auto bit = [&](uint32_t b) { return hn::Set(di, static_cast<int32_t>(b)); };
  const auto valid_bit = bit(kCodeValidBit), in_background_bit = bit(kCodeInBackgroundBit);
  const auto out_background_bit = bit(kCodeOutBackgroundBit), hue_mask = bit(kCodeHueMask);

  // Counted on the scalar ports (mask popcounts), which the vector arithmetic leaves idle.
  int64_t inside_in = 0, match = 0, background_in = 0;
  // Highway 1.0 has no integer >= or <=: compare against shifted bounds instead.
  const hn::RebindToUnsigned<decltype(di)> du;
  const auto turn = hn::Set(di, 3600), threshold_plus_one = hn::Set(di, in.threshold_match + 1);
  for (size_t i = 0; i < in.in_padded; i += lanes) {
    MI inside;
    const VI code = project(in.in_x, in.in_y, i, &inside);
    const auto model_hue = hn::LoadU(di, in.in_hue + i);
    // The circular distance min(d, 3600 - d); unsigned, so that for kNoModelHue the negative
    // 3600 - d loses and the distance stays far above any threshold.
    const auto d = hn::Abs(hn::Sub(hn::And(code, hue_mask), model_hue));
    const auto circular = hn::BitCast(di, hn::Min(hn::BitCast(du, d), hn::BitCast(du, hn::Sub(turn, d))));
    auto is_match = hn::And(hn::And(inside, hn::TestBit(code, valid_bit)), hn::Lt(circular, threshold_plus_one));
    if constexpr (kTone) {
      // |pixel tone - point tone|, linear; kNoModelTone keeps it far above any threshold.
      const auto tone_distance = hn::Abs(hn::Sub(hn::And(code, hue_mask), hn::LoadU(di, in.in_tone + i)));
      is_match = hn::Or(is_match, hn::And(hn::And(inside, hn::TestBit(code, bit(kCodeAchromaticBit))),
                                          hn::Lt(tone_distance, hn::Set(di, in.threshold_tone + 1))));
    }
    const auto is_background = hn::AndNot(is_match, hn::And(inside, hn::TestBit(code, in_background_bit)));
    inside_in += static_cast<int64_t>(hn::CountTrue(di, inside));
    match += static_cast<int64_t>(hn::CountTrue(di, is_match));
    background_in += static_cast<int64_t>(hn::CountTrue(di, is_background));
  }
  int64_t inside_out = 0, background_out = 0;
  for (size_t i = 0; i < in.out_padded; i += lanes) {
    MI inside;
    const VI code = project(in.out_x, in.out_y, i, &inside);
    inside_out += static_cast<int64_t>(hn::CountTrue(di, inside));
    background_out += static_cast<int64_t>(hn::CountTrue(di, hn::And(inside, hn::TestBit(code, out_background_bit))));
  }
  counts->inside_in = inside_in;
  counts->match = match;
  counts->background_in = background_in;
  counts->inside_out = inside_out;
  counts->background_out = background_out;
}

void CountVotesImpl(const KernelInput& in, KernelCounts* counts) { CountVotesT<false>(in, counts); }
void CountVotesToneImpl(const KernelInput& in, KernelCounts* counts) { CountVotesT<true>(in, counts); }

const char* TargetNameImpl() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace photomodel
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photomodel {
HWY_EXPORT(CountVotesImpl);
HWY_EXPORT(CountVotesToneImpl);
HWY_EXPORT(TargetNameImpl);

void CountVotes(const KernelInput& input, KernelCounts* counts) {
  if (input.in_tone) {
    HWY_DYNAMIC_DISPATCH(CountVotesToneImpl)(input, counts);
  } else {
    HWY_DYNAMIC_DISPATCH(CountVotesImpl)(input, counts);
  }
}

const char* FitnessKernelTarget() { return HWY_DYNAMIC_DISPATCH(TargetNameImpl)(); }

std::vector<int64_t> AvailableKernelTargets() { return hwy::SupportedAndGeneratedTargets(); }

void ForceKernelTarget(int64_t target) { hwy::SetSupportedTargetsForTest(target); }

const char* KernelTargetName(int64_t target) { return hwy::TargetName(target); }
}  // namespace photomodel
#endif
