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

void CountVotesImpl(const KernelInput& in, KernelCounts* counts) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::RebindToUnsigned<decltype(df)> du;
  const size_t lanes = hn::Lanes(df);
  const float* h = in.homography.h;
  const auto h0 = hn::Set(df, h[0]), h1 = hn::Set(df, h[1]), h2 = hn::Set(df, h[2]);
  const auto h3 = hn::Set(df, h[3]), h4 = hn::Set(df, h[4]), h5 = hn::Set(df, h[5]);
  const auto h6 = hn::Set(df, h[6]), h7 = hn::Set(df, h[7]), h8 = hn::Set(df, h[8]);
  const auto zero_f = hn::Zero(df), minus_half = hn::Set(df, -0.5f), half = hn::Set(df, 0.5f);
  const auto max_u = hn::Set(df, in.width - 0.5f), max_v = hn::Set(df, in.height - 0.5f);
  const auto width = hn::Set(di, in.width);
  const int32_t* codes = reinterpret_cast<const int32_t*>(in.codes);

  // Projects `lanes` points; returns the inside mask (as int mask) and the pixel codes.
  auto project = [&](const float* xs, const float* ys, size_t i, hn::Mask<decltype(di)>* inside) {
    const auto x = hn::LoadU(df, xs + i), y = hn::LoadU(df, ys + i);
    const auto w = hn::Add(hn::Add(hn::Mul(h6, x), hn::Mul(h7, y)), h8);
    const auto u = hn::Div(hn::Add(hn::Add(hn::Mul(h0, x), hn::Mul(h1, y)), h2), w);
    const auto v = hn::Div(hn::Add(hn::Add(hn::Mul(h3, x), hn::Mul(h4, y)), h5), w);
    const auto in_f = hn::And(hn::And(hn::And(hn::Gt(w, zero_f), hn::Ge(u, minus_half)),
                                      hn::And(hn::Lt(u, max_u), hn::Ge(v, minus_half))),
                              hn::Lt(v, max_v));
    *inside = hn::RebindMask(di, in_f);
    const auto column = hn::ConvertTo(di, hn::Add(u, half));
    const auto row = hn::ConvertTo(di, hn::Add(v, half));
    const auto index = hn::IfThenElseZero(*inside, hn::Add(hn::Mul(row, width), column));
    return hn::GatherIndex(di, codes, index);
  };
  auto bit_set = [&](decltype(hn::Zero(di)) code, uint32_t bit) {
    return hn::Ne(hn::And(code, hn::Set(di, static_cast<int32_t>(bit))), hn::Zero(di));
  };
  // Counters: a true mask lane is all ones (-1), so subtracting it counts.
  auto count = [&](decltype(hn::Zero(di)) acc, hn::Mask<decltype(di)> m) {
    return hn::Sub(acc, hn::VecFromMask(di, m));
  };

  auto inside_in = hn::Zero(di), match = hn::Zero(di), background_in = hn::Zero(di);
  const auto hue_mask = hn::Set(di, static_cast<int32_t>(kCodeHueMask));
  // Highway 1.0 has no integer >= or <=: compare against shifted bounds instead.
  const auto turn = hn::Set(di, 3600), threshold_plus_one = hn::Set(di, in.threshold_match + 1);
  const auto minus_one = hn::Set(di, -1);
  for (size_t i = 0; i < in.in_padded; i += lanes) {
    hn::Mask<decltype(di)> inside;
    const auto code = project(in.in_x, in.in_y, i, &inside);
    const auto model_hue = hn::LoadU(di, in.in_hue + i);
    auto d = hn::Abs(hn::Sub(hn::And(code, hue_mask), model_hue));
    d = hn::Min(d, hn::Sub(turn, d));
    const auto is_match = hn::And(hn::And(inside, bit_set(code, kCodeValidBit)),
                                  hn::And(hn::Gt(model_hue, minus_one), hn::Lt(d, threshold_plus_one)));
    const auto is_background = hn::AndNot(is_match, hn::And(inside, bit_set(code, kCodeInBackgroundBit)));
    inside_in = count(inside_in, inside);
    match = count(match, is_match);
    background_in = count(background_in, is_background);
  }
  auto inside_out = hn::Zero(di), background_out = hn::Zero(di);
  for (size_t i = 0; i < in.out_padded; i += lanes) {
    hn::Mask<decltype(di)> inside;
    const auto code = project(in.out_x, in.out_y, i, &inside);
    inside_out = count(inside_out, inside);
    background_out = count(background_out, hn::And(inside, bit_set(code, kCodeOutBackgroundBit)));
  }
  (void)du;
  counts->inside_in = hn::GetLane(hn::SumOfLanes(di, inside_in));
  counts->match = hn::GetLane(hn::SumOfLanes(di, match));
  counts->background_in = hn::GetLane(hn::SumOfLanes(di, background_in));
  counts->inside_out = hn::GetLane(hn::SumOfLanes(di, inside_out));
  counts->background_out = hn::GetLane(hn::SumOfLanes(di, background_out));
}

const char* TargetNameImpl() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace photomodel
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photomodel {
HWY_EXPORT(CountVotesImpl);
HWY_EXPORT(TargetNameImpl);

void CountVotes(const KernelInput& input, KernelCounts* counts) {
  HWY_DYNAMIC_DISPATCH(CountVotesImpl)(input, counts);
}

const char* FitnessKernelTarget() { return HWY_DYNAMIC_DISPATCH(TargetNameImpl)(); }

std::vector<int64_t> AvailableKernelTargets() { return hwy::SupportedAndGeneratedTargets(); }

void ForceKernelTarget(int64_t target) { hwy::SetSupportedTargetsForTest(target); }

const char* KernelTargetName(int64_t target) { return hwy::TargetName(target); }
}  // namespace photomodel
#endif
