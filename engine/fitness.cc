#include "engine/fitness.h"

#include <cmath>

#include "engine/error.h"

namespace photomodel {

FitnessEvaluator::FitnessEvaluator(const PhotoModel& model, const PreparedFrame& frame,
                                   const FitnessOptions& options)
    : model_(model), frame_(frame), options_(options) {
  options_.Validate("fitness options");
  model_.Validate("photo-model");
  background_tenths_ = static_cast<int>(std::lround(model_.background_hue_deg * 10.0)) % kHueTenthsPerTurn;
  t_match_ = options_.ThresholdTenths(options_.threshold_in_match);
  t_in_background_ = options_.ThresholdTenths(options_.threshold_in_background);
  t_out_background_ = options_.ThresholdTenths(options_.threshold_out_background);

  for (const auto& p : model_.points) {
    if (p.inner) {
      in_x_.push_back(p.x_mm);
      in_y_.push_back(p.y_mm);
      in_hue_.push_back(std::isfinite(p.hue_deg)
                            ? static_cast<int32_t>(std::lround(p.hue_deg * 10.0)) % kHueTenthsPerTurn
                            : kNoModelHue);
    } else {
      out_x_.push_back(p.x_mm);
      out_y_.push_back(p.y_mm);
    }
  }
  in_count_ = in_x_.size();
  out_count_ = out_x_.size();
  // Pad to whole SIMD vectors with points that are never inside (NaN fails every comparison).
  auto padded = [](size_t n) { return (n + kKernelPadding - 1) / kKernelPadding * kKernelPadding; };
  in_x_.resize(padded(in_count_), NAN);
  in_y_.resize(padded(in_count_), NAN);
  in_hue_.resize(padded(in_count_), kNoModelHue);
  out_x_.resize(padded(out_count_), NAN);
  out_y_.resize(padded(out_count_), NAN);
  for (int side = 0; side < 2; ++side) {
    const cv::Mat& hue = frame_.hue[side];
    auto& codes = pixel_code_[side];
    // The kernel's float pixel indices are exact below 2^24 pixels (16.7 MP: a 4928 x 3264
    // camera such as the Nikon D5100 fits).
    if (hue.total() >= (size_t{1} << 24))
      throw InputError("hue image", "at most 16777215 pixels per image for the fitness kernel");
    codes.assign(hue.total() + kCodePadding, 0);
    for (int r = 0; r < hue.rows; ++r) {
      const int16_t* h = hue.ptr<int16_t>(r);
      for (int c = 0; c < hue.cols; ++c) {
        PixelCode code = 0;
        if (h[c] != kNoHue) {
          const int d = CircularDifferenceTenths(h[c], background_tenths_);
          uint32_t bits = static_cast<uint32_t>(h[c]) | kCodeValidBit;
          if (d <= t_in_background_) bits |= kCodeInBackgroundBit;
          if (d <= t_out_background_) bits |= kCodeOutBackgroundBit;
          code = static_cast<PixelCode>(bits);
        }
        codes[static_cast<size_t>(r) * hue.cols + c] = code;
      }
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

double FitnessEvaluator::Score(const VoteCounts& n) const {
  const FitnessOptions& o = options_;
  const bool otherwise = o.out_of_image == OutOfImageRule::kOtherwise;
  double sum = n.in_match * o.vote_in_match + n.in_background * o.vote_in_background +
               (n.in_other + (otherwise ? n.in_outside : 0)) * o.vote_in_other +
               n.out_background * o.vote_out_background +
               (n.out_other + (otherwise ? n.out_outside : 0)) * o.vote_out_other;
  switch (o.normalization) {
    case Normalization::kModelPoints: return sum / static_cast<double>(model_.points.size());
    case Normalization::kInnerPoints: return sum / static_cast<double>(in_count_);
    case Normalization::kNone: return sum;
  }
  return sum;
}

VoteCounts FitnessEvaluator::CountFast(int side, const PlaneHomography& h) const {
  KernelInput in;
  in.in_x = in_x_.data();
  in.in_y = in_y_.data();
  in.in_hue = in_hue_.data();
  in.in_padded = in_x_.size();
  in.out_x = out_x_.data();
  in.out_y = out_y_.data();
  in.out_padded = out_x_.size();
  in.homography = h;
  in.width = frame_.hue[side].cols;
  in.height = frame_.hue[side].rows;
  in.codes = pixel_code_[side].data();
  in.threshold_match = t_match_;
  KernelCounts k;
  CountVotes(in, &k);
  VoteCounts n;
  n.in_match = static_cast<int>(k.match);
  n.in_background = static_cast<int>(k.background_in);
  n.in_other = static_cast<int>(k.inside_in - k.match - k.background_in);
  n.in_outside = static_cast<int>(in_count_ - k.inside_in);
  n.out_background = static_cast<int>(k.background_out);
  n.out_other = static_cast<int>(k.inside_out - k.background_out);
  n.out_outside = static_cast<int>(out_count_ - k.inside_out);
  return n;
}

FitnessResult FitnessEvaluator::Evaluate(const Pose& hand_from_model) const {
  FitnessResult r;
  for (int side = 0; side < 2; ++side) r.counts[side] = CountFast(side, Homography(side, hand_from_model));
  r.f_left = Score(r.counts[0]);
  r.f_right = Score(r.counts[1]);
  r.f = 0.5 * (r.f_left + r.f_right);
  return r;
}

FitnessResult FitnessEvaluator::EvaluateReference(const Pose& hand_from_model) const {
  FitnessResult r;
  for (int side = 0; side < 2; ++side) {
    const PlaneHomography h = Homography(side, hand_from_model);
    const cv::Mat& hue = frame_.hue[side];
    VoteCounts& n = r.counts[side];
    for (const ModelPoint& p : model_.points) {
      int column = 0, row = 0;
      if (!ProjectToPixel(h, p.x_mm, p.y_mm, hue.cols, hue.rows, &column, &row)) {
        (p.inner ? n.in_outside : n.out_outside)++;
        continue;
      }
      const int16_t image_hue = hue.at<int16_t>(row, column);
      const bool has_hue = image_hue != kNoHue;
      const bool like_background_in =
          has_hue && CircularDifferenceTenths(image_hue, background_tenths_) <= t_in_background_;
      const bool like_background_out =
          has_hue && CircularDifferenceTenths(image_hue, background_tenths_) <= t_out_background_;
      if (p.inner) {
        const bool model_has_hue = std::isfinite(p.hue_deg);
        const int model_hue =
            model_has_hue ? static_cast<int>(std::lround(p.hue_deg * 10.0)) % kHueTenthsPerTurn : 0;
        if (has_hue && model_has_hue && CircularDifferenceTenths(image_hue, model_hue) <= t_match_) {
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
  r.f_left = Score(r.counts[0]);
  r.f_right = Score(r.counts[1]);
  r.f = 0.5 * (r.f_left + r.f_right);
  return r;
}

}  // namespace photomodel
