#include "engine/fitness.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "engine/error.h"
#include "engine/sheet_value.h"

namespace photomodel {

int32_t FitnessEvaluator::ToneCode(double value, double sheet_value) {
  return FitnessOptions::ToneUnits(value / sheet_value);
}

FitnessEvaluator::FitnessEvaluator(const PhotoModel& model, const PreparedFrame& frame,
                                   const FitnessOptions& options)
    : model_(model), frame_(frame), options_(options) {
  options_.Validate("fitness options");
  model_.Validate("photo-model");
  by_value_ = model_.options.achromatic_points == AchromaticPoints::kValue;
  background_tenths_ = static_cast<int>(std::lround(model_.background_hue_deg * 10.0)) % kHueTenthsPerTurn;
  t_match_ = options_.ThresholdTenths(options_.threshold_in_match);
  t_in_background_ = options_.ThresholdTenths(options_.threshold_in_background);
  t_out_background_ = options_.ThresholdTenths(options_.threshold_out_background);

  for (size_t i = 0; i < model_.points.size(); ++i) (model_.points[i].inner ? in_order_ : out_order_).push_back(i);
  // The coarse-to-fine order: every 16th point first, then the rest of every 4th, then the others,
  // each group in the model's own (raster) order, so that every prefix covers the whole cloth and
  // neighbouring slots stay neighbours in the image. Counting does not depend on the order.
  for (auto* order : {&in_order_, &out_order_}) {
    std::vector<size_t> by_level;
    for (int level = 0; level < 3; ++level)
      for (size_t k = 0; k < order->size(); ++k)
        if ((k % 16 == 0 ? 0 : k % 4 == 0 ? 1 : 2) == level) by_level.push_back((*order)[k]);
    *order = std::move(by_level);
  }
  for (size_t i : in_order_) {
    const ModelPoint& p = model_.points[i];
    in_x_.push_back(p.x_mm);
    in_y_.push_back(p.y_mm);
    in_hue_.push_back(std::isfinite(p.hue_deg) && !p.achromatic
                          ? static_cast<int32_t>(std::lround(p.hue_deg * 10.0)) % kHueTenthsPerTurn
                          : kNoModelHue);
    in_tone_.push_back(p.achromatic ? ToneCode(p.value, model_.background_value) : kNoModelTone);
    tone_votes_ = tone_votes_ || (by_value_ && p.achromatic);
  }
  for (size_t i : out_order_) {
    out_x_.push_back(model_.points[i].x_mm);
    out_y_.push_back(model_.points[i].y_mm);
  }
  const float soft_width_tenths =
      static_cast<float>(options_.soft_width * DegreesPerUnit(options_.hue_scale) * 10.0);
  auto soft = [&](int threshold_tenths) {
    return SoftThreshold{static_cast<float>(threshold_tenths) + soft_width_tenths, 0.5f / soft_width_tenths};
  };
  soft_.match = soft(t_match_);
  soft_.in_background = soft(t_in_background_);
  soft_.out_background = soft(t_out_background_);
  soft_.background_hue = background_tenths_;
  soft_.in_other = static_cast<float>(options_.vote_in_other);
  soft_.in_background_minus_other = static_cast<float>(options_.vote_in_background - options_.vote_in_other);
  soft_.in_match = static_cast<float>(options_.vote_in_match);
  soft_.out_other = static_cast<float>(options_.vote_out_other);
  soft_.out_background_minus_other = static_cast<float>(options_.vote_out_background - options_.vote_out_other);
  soft_.in_match_minus_other = static_cast<float>(options_.vote_in_match - options_.vote_in_other);
  t_tone_ = FitnessOptions::ToneUnits(options_.value_threshold);
  const float tone_width = static_cast<float>(options_.value_soft_width * 1000.0);
  soft_.tone = SoftThreshold{static_cast<float>(t_tone_) + tone_width, 0.5f / tone_width};
  in_count_ = in_x_.size();
  out_count_ = out_x_.size();
  // Pad to whole SIMD vectors with points that are never inside (NaN fails every comparison).
  auto padded = [](size_t n) { return (n + kKernelPadding - 1) / kKernelPadding * kKernelPadding; };
  in_x_.resize(padded(in_count_), NAN);
  in_y_.resize(padded(in_count_), NAN);
  in_hue_.resize(padded(in_count_), kNoModelHue);
  in_tone_.resize(padded(in_count_), kNoModelTone);
  out_x_.resize(padded(out_count_), NAN);
  out_y_.resize(padded(out_count_), NAN);
  // A chromatic pixel's code depends on its hue alone: one table per evaluator, not the circular
  // difference per pixel (the pass below ran twice per tracking frame).
  auto chromatic_code = [&](int hue_tenths) {
    const int d = CircularDifferenceTenths(hue_tenths, background_tenths_);
    uint32_t bits = static_cast<uint32_t>(hue_tenths) | kCodeValidBit;
    if (d <= t_in_background_) bits |= kCodeInBackgroundBit;
    if (d <= t_out_background_) bits |= kCodeOutBackgroundBit;
    return static_cast<PixelCode>(bits);
  };
  // Index h + 1, so that kNoHue (-1) gives 0: no hue, no vote either way.
  std::array<PixelCode, kHueTenthsPerTurn + 1> hue_code{};
  for (int h = 0; h < kHueTenthsPerTurn; ++h) hue_code[h + 1] = chromatic_code(h);
  auto code_of_hue = [&](int16_t h) {
    const unsigned index = static_cast<unsigned>(h + 1);
    return index <= static_cast<unsigned>(kHueTenthsPerTurn) ? hue_code[index] : chromatic_code(h);
  };
  std::array<bool, 256> achromatic_chroma{};  // by value: a chroma below the model's min_chroma
  if (by_value_)
    for (int c = 0; c < 256; ++c)
      achromatic_chroma[c] = IsAchromaticTone(c, model_.options.min_chroma);
  for (int side = 0; side < 2; ++side) {
    const cv::Mat& hue = frame_.hue[side];
    auto& codes = pixel_code_[side];
    // The kernel's float pixel indices are exact below 2^24 pixels (16.7 MP: a 4928 x 3264
    // camera such as the Nikon D5100 fits).
    if (hue.total() >= (size_t{1} << 24))
      throw InputError("hue image", "at most 16777215 pixels per image for the fitness kernel");
    codes.assign(hue.total() + kCodePadding, 0);
    if (!by_value_) {
      for (int r = 0; r < hue.rows; ++r) {
        const int16_t* h = hue.ptr<int16_t>(r);
        PixelCode* out = codes.data() + static_cast<size_t>(r) * hue.cols;
        for (int c = 0; c < hue.cols; ++c) out[c] = code_of_hue(h[c]);
      }
      continue;
    }
    // Achromatic pixels carry their tone instead of a hue: values relative to the sheet's in this
    // image (its median, or the model's when too little of the sheet is seen), by a table.
    const cv::Mat& tone = frame_.Tone(side);
    if (tone.size() != hue.size() || tone.type() != CV_8UC2)
      throw InputError("prepared frame",
                       "no tone image of the hue image's size: the model's achromatic "
                       "points need one (PrepareFrame makes it)");
    sheet_value_[side] = photomodel::SheetValue(hue, tone, background_tenths_, t_in_background_,
                                                model_.options.min_chroma)
                             .value_or(model_.background_value);
    std::array<PixelCode, 256> tone_pixel_code{};
    for (int v = 0; v < 256; ++v)
      tone_pixel_code[v] = AchromaticCode(ToneCode(v / 255.0, sheet_value_[side]));
    for (int r = 0; r < hue.rows; ++r) {
      const int16_t* h = hue.ptr<int16_t>(r);
      const uint8_t* t = tone.ptr<uint8_t>(r);
      PixelCode* out = codes.data() + static_cast<size_t>(r) * hue.cols;
      for (int c = 0; c < hue.cols; ++c)
        out[c] = achromatic_chroma[t[2 * c + 1]] ? tone_pixel_code[t[2 * c]] : code_of_hue(h[c]);
    }
  }
}

PlaneHomography FitnessEvaluator::Homography(int side, const Pose& hand_from_model) const {
  const RigidTransform camera_from_model =
      frame_.camera_from_hand[side] * PoseToTransform(hand_from_model);
  Eigen::Matrix3d plane;  // columns: model x axis, y axis, origin (points have z = 0)
  plane.col(0) = camera_from_model.linear().col(0);
  plane.col(1) = camera_from_model.linear().col(1);
  plane.col(2) = camera_from_model.translation();
  const PinholeCamera& c = frame_.camera[side];
  Eigen::Matrix3d k;  // the intrinsics, with the half-pixel shift to lookup coordinates
  k << c.fx, 0, c.cx + 0.5, 0, c.fy, c.cy + 0.5, 0, 0, 1;
  const Eigen::Matrix3d h = k * plane;
  PlaneHomography out;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) out.h[3 * r + col] = static_cast<float>(h(r, col));
  return out;
}

namespace {

size_t PaddedCount(size_t n) { return (n + kKernelPadding - 1) / kKernelPadding * kKernelPadding; }

}  // namespace

ModelSubset FitnessEvaluator::Subset(int divisor) const {
  if (divisor < 1) throw InputError("model subset", "expected a divisor >= 1");
  auto part = [&](size_t n) {
    const size_t wanted = PaddedCount((n + static_cast<size_t>(divisor) - 1) / static_cast<size_t>(divisor));
    return std::min(wanted, n);
  };
  return ModelSubset{part(in_count_), part(out_count_)};
}

double FitnessEvaluator::Normalize(double sum_in, double sum_out, const ModelSubset& subset, size_t seen_in,
                                   size_t seen_out) const {
  const bool whole = subset.in == in_count_ && subset.out == out_count_;
  double sum = 0;
  if (options_.out_of_image == OutOfImageRule::kInViewMean) {
    // Each kind's points out of view vote its in-view mean times its share in view, and a coarse
    // model's sum is scaled up to its kind's count: sum x (all / part) x (2 - seen / part).
    auto scaled = [](double kind_sum, size_t all, size_t part, size_t seen) {
      if (part == 0) return 0.0;
      const double p = static_cast<double>(part);
      return kind_sum * (static_cast<double>(all) / p) * (2.0 - static_cast<double>(seen) / p);
    };
    sum = scaled(sum_in, in_count_, subset.in, seen_in) + scaled(sum_out, out_count_, subset.out, seen_out);
  } else {
    // A coarse model estimates the whole model's sum: each kind of point scaled up to its count.
    sum = whole ? sum_in + sum_out
                : sum_in * static_cast<double>(in_count_) / static_cast<double>(subset.in) +
                      sum_out * static_cast<double>(out_count_) / static_cast<double>(subset.out);
  }
  switch (options_.normalization) {
    case Normalization::kModelPoints: return sum / static_cast<double>(model_.points.size());
    case Normalization::kInnerPoints: return sum / static_cast<double>(in_count_);
    case Normalization::kNone: return sum;
  }
  return sum;
}

double FitnessEvaluator::Score(const VoteCounts& n, const ModelSubset& subset) const {
  const FitnessOptions& o = options_;
  const bool otherwise = o.out_of_image == OutOfImageRule::kOtherwise;
  const double sum_in = n.in_match * o.vote_in_match + n.in_background * o.vote_in_background +
                        (n.in_other + (otherwise ? n.in_outside : 0)) * o.vote_in_other;
  const double sum_out = n.out_background * o.vote_out_background +
                         (n.out_other + (otherwise ? n.out_outside : 0)) * o.vote_out_other;
  const size_t seen_in = subset.in - static_cast<size_t>(n.in_outside);
  const size_t seen_out = subset.out - static_cast<size_t>(n.out_outside);
  if (subset.in == in_count_ && subset.out == out_count_ && o.out_of_image != OutOfImageRule::kInViewMean) {
    // The whole model: the paper's sum in its original order (bit for bit as before subsets).
    return Normalize(n.in_match * o.vote_in_match + n.in_background * o.vote_in_background +
                         (n.in_other + (otherwise ? n.in_outside : 0)) * o.vote_in_other +
                         n.out_background * o.vote_out_background +
                         (n.out_other + (otherwise ? n.out_outside : 0)) * o.vote_out_other,
                     0.0, subset, seen_in, seen_out);
  }
  return Normalize(sum_in, sum_out, subset, seen_in, seen_out);
}

VoteCounts FitnessEvaluator::CountFast(int side, const PlaneHomography& h, const ModelSubset& subset) const {
  KernelInput in;
  in.in_x = in_x_.data();
  in.in_y = in_y_.data();
  in.in_hue = in_hue_.data();
  in.in_padded = PaddedCount(subset.in);
  in.out_x = out_x_.data();
  in.out_y = out_y_.data();
  in.out_padded = PaddedCount(subset.out);
  in.homography = h;
  in.width = frame_.hue[side].cols;
  in.height = frame_.hue[side].rows;
  in.codes = pixel_code_[side].data();
  in.threshold_match = t_match_;
  if (tone_votes_) {
    in.in_tone = in_tone_.data();
    in.threshold_tone = t_tone_;
  }
  KernelCounts k;
  CountVotes(in, &k);
  VoteCounts n;
  n.in_match = static_cast<int>(k.match);
  n.in_background = static_cast<int>(k.background_in);
  n.in_other = static_cast<int>(k.inside_in - k.match - k.background_in);
  n.in_outside = static_cast<int>(subset.in - k.inside_in);
  n.out_background = static_cast<int>(k.background_out);
  n.out_other = static_cast<int>(k.inside_out - k.background_out);
  n.out_outside = static_cast<int>(subset.out - k.inside_out);
  return n;
}

FitnessResult FitnessEvaluator::Evaluate(const Pose& hand_from_model, const ModelSubset& subset) const {
  FitnessResult r;
  for (int side = 0; side < 2; ++side)
    r.counts[side] = CountFast(side, Homography(side, hand_from_model), subset);
  r.f_left = Score(r.counts[0], subset);
  r.f_right = Score(r.counts[1], subset);
  r.f = 0.5 * (r.f_left + r.f_right);
  return r;
}

double FitnessEvaluator::F(const Pose& hand_from_model) const {
  return options_.form == FitnessForm::kContinuous ? EvaluateContinuous(hand_from_model).f
                                                   : Evaluate(hand_from_model).f;
}

FitnessResult FitnessEvaluator::EvaluateReference(const Pose& hand_from_model, const ModelSubset& subset) const {
  FitnessResult r;
  for (int side = 0; side < 2; ++side) {
    const PlaneHomography h = Homography(side, hand_from_model);
    const cv::Mat& hue = frame_.hue[side];
    VoteCounts& n = r.counts[side];
    for (size_t k = 0; k < subset.in + subset.out; ++k) {
      const ModelPoint& p = model_.points[k < subset.in ? in_order_[k] : out_order_[k - subset.in]];
      int column = 0, row = 0;
      if (!ProjectToPixel(h, p.x_mm, p.y_mm, hue.cols, hue.rows, &column, &row)) {
        (p.inner ? n.in_outside : n.out_outside)++;
        continue;
      }
      const int16_t image_hue = hue.at<int16_t>(row, column);
      // With achromatic points, a pixel below min_chroma has a tone instead of a hue.
      const cv::Vec2b tone = by_value_ ? frame_.Tone(side).at<cv::Vec2b>(row, column) : cv::Vec2b(0, kNoToneChroma);
      const bool achromatic_pixel = IsAchromaticPixel(tone);
      const bool has_hue = image_hue != kNoHue && !achromatic_pixel;
      const bool like_background_in =
          has_hue && CircularDifferenceTenths(image_hue, background_tenths_) <= t_in_background_;
      const bool like_background_out =
          has_hue && CircularDifferenceTenths(image_hue, background_tenths_) <= t_out_background_;
      if (p.inner) {
        const bool model_has_hue = std::isfinite(p.hue_deg) && !p.achromatic;
        const int model_hue =
            model_has_hue ? static_cast<int>(std::lround(p.hue_deg * 10.0)) % kHueTenthsPerTurn : 0;
        if (has_hue && model_has_hue && CircularDifferenceTenths(image_hue, model_hue) <= t_match_) {
          n.in_match++;
        } else if (achromatic_pixel && p.achromatic &&
                   std::abs(ToneCode(tone[0] / 255.0, sheet_value_[side]) -
                            ToneCode(p.value, model_.background_value)) <= t_tone_) {
          n.in_match++;
        } else if (like_background_in) {
          n.in_background++;
        } else {
          n.in_other++;
        }
      } else {
        if (like_background_out) {
          n.out_background++;
        } else {
          n.out_other++;
        }
      }
    }
  }
  r.f_left = Score(r.counts[0], subset);
  r.f_right = Score(r.counts[1], subset);
  r.f = 0.5 * (r.f_left + r.f_right);
  return r;
}

double FitnessEvaluator::SoftVotesFast(int side, const PlaneHomography& h, const ModelSubset& subset) const {
  ContinuousKernelInput in;
  in.in_x = in_x_.data();
  in.in_y = in_y_.data();
  in.in_hue = in_hue_.data();
  in.in_tone = tone_votes_ ? in_tone_.data() : nullptr;
  in.in_count = PaddedCount(subset.in);
  in.out_x = out_x_.data();
  in.out_y = out_y_.data();
  in.out_count = PaddedCount(subset.out);
  in.homography = h;
  in.width = frame_.hue[side].cols;
  in.height = frame_.hue[side].rows;
  in.codes = pixel_code_[side].data();
  in.params = soft_;
  ContinuousKernelSums k;
  SumSoftVotes(in, &k);
  double sum_in = k.votes_in, sum_out = k.votes_out;
  if (options_.out_of_image == OutOfImageRule::kOtherwise) {
    sum_in += static_cast<double>(subset.in - static_cast<size_t>(k.inside_in)) * options_.vote_in_other;
    sum_out += static_cast<double>(subset.out - static_cast<size_t>(k.inside_out)) * options_.vote_out_other;
  }
  return Normalize(sum_in, sum_out, subset, static_cast<size_t>(k.inside_in), static_cast<size_t>(k.inside_out));
}

namespace {

void RequireBilinearSize(const cv::Mat& hue) {
  if (hue.cols < 2 || hue.rows < 2)
    throw InputError("hue image", "the continuous fitness needs at least 2 x 2 pixels");
}

}  // namespace

ContinuousFitnessResult FitnessEvaluator::EvaluateContinuous(const Pose& hand_from_model,
                                                             const ModelSubset& subset) const {
  ContinuousFitnessResult r;
  double* f[2] = {&r.f_left, &r.f_right};
  for (int side = 0; side < 2; ++side) {
    RequireBilinearSize(frame_.hue[side]);
    *f[side] = SoftVotesFast(side, Homography(side, hand_from_model), subset);
  }
  r.f = 0.5 * (r.f_left + r.f_right);
  return r;
}

ContinuousFitnessResult FitnessEvaluator::EvaluateContinuousReference(const Pose& hand_from_model,
                                                                      const ModelSubset& subset) const {
  ContinuousFitnessResult r;
  double* f[2] = {&r.f_left, &r.f_right};
  const bool otherwise = options_.out_of_image == OutOfImageRule::kOtherwise;
  for (int side = 0; side < 2; ++side) {
    const cv::Mat& hue = frame_.hue[side];
    RequireBilinearSize(hue);
    const PlaneHomography h = Homography(side, hand_from_model);
    // The pixel's hue as the kernel's code sees it: valid or not, 12-bit tenths.
    auto code_at = [&](int row, int column) {
      if (by_value_) {
        const cv::Vec2b tone = frame_.Tone(side).at<cv::Vec2b>(row, column);
        if (IsAchromaticPixel(tone))
          return AchromaticCode(ToneCode(tone[0] / 255.0, sheet_value_[side]));
      }
      const int16_t v = hue.at<int16_t>(row, column);
      return v == kNoHue ? PixelCode{0} : static_cast<PixelCode>(static_cast<uint32_t>(v) | kCodeValidBit);
    };
    double sum[2] = {0, 0};  // S_in, S_out
    size_t seen[2] = {0, 0};
    for (size_t k = 0; k < subset.in + subset.out; ++k) {
      const bool inner = k < subset.in;
      const ModelPoint& p = model_.points[inner ? in_order_[k] : out_order_[k - subset.in]];
      float c = 0, rr = 0;
      if (!ProjectToLookup(h, static_cast<float>(p.x_mm), static_cast<float>(p.y_mm), hue.cols, hue.rows, &c, &rr)) {
        if (otherwise) sum[inner ? 0 : 1] += inner ? options_.vote_in_other : options_.vote_out_other;
        continue;
      }
      ++seen[inner ? 0 : 1];
      const BilinearSample b = BilinearAt(c, rr, hue.cols, hue.rows);
      const PixelCode codes[4] = {code_at(b.row, b.column), code_at(b.row, b.column + 1),
                                  code_at(b.row + 1, b.column), code_at(b.row + 1, b.column + 1)};
      float votes[4];
      for (int q = 0; q < 4; ++q)
        votes[q] = inner ? InnerPixelVote(codes[q], in_hue_[k], in_tone_[k], soft_) : OuterPixelVote(codes[q], soft_);
      sum[inner ? 0 : 1] += BilinearBlend(votes[0], votes[1], votes[2], votes[3], b.fx, b.fy);
    }
    *f[side] = Normalize(sum[0], sum[1], subset, seen[0], seen[1]);
  }
  r.f = 0.5 * (r.f_left + r.f_right);
  return r;
}

}  // namespace photomodel
