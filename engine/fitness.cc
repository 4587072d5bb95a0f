#include "engine/fitness.h"

#include <cmath>

#include "engine/error.h"

namespace photomodel {
namespace {

// Packed per-pixel code for the fast path: bits 0-11 hue in tenths (0..3599), bit 12 valid hue,
// bit 13 "like the background" for S_in (Eq. 3), bit 14 "like the background" for S_out (Eq. 4).
constexpr uint32_t kHueMask = 0xFFF;
constexpr uint32_t kValidBit = 1u << 12;
constexpr uint32_t kInBackgroundBit = 1u << 13;
constexpr uint32_t kOutBackgroundBit = 1u << 14;

}  // namespace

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
                            : -1);
    } else {
      out_x_.push_back(p.x_mm);
      out_y_.push_back(p.y_mm);
    }
  }
  for (int side = 0; side < 2; ++side) {
    const cv::Mat& hue = frame_.hue[side];
    auto& codes = pixel_code_[side];
    codes.resize(hue.total());
    for (int r = 0; r < hue.rows; ++r) {
      const int16_t* h = hue.ptr<int16_t>(r);
      for (int c = 0; c < hue.cols; ++c) {
        uint32_t code = 0;
        if (h[c] != kNoHue) {
          const int d = CircularDifferenceTenths(h[c], background_tenths_);
          code = static_cast<uint32_t>(h[c]) | kValidBit;
          if (d <= t_in_background_) code |= kInBackgroundBit;
          if (d <= t_out_background_) code |= kOutBackgroundBit;
        }
        codes[static_cast<size_t>(r) * hue.cols + c] = code;
      }
    }
  }
}

Eigen::Matrix3d FitnessEvaluator::Homography(int side, const Pose& hand_from_model) const {
  const RigidTransform camera_from_model =
      frame_.camera_from_hand[side] * PoseToTransform(hand_from_model);
  Eigen::Matrix3d plane;  // columns: model x axis, y axis, origin (points have z = 0)
  plane.col(0) = camera_from_model.linear().col(0);
  plane.col(1) = camera_from_model.linear().col(1);
  plane.col(2) = camera_from_model.translation();
  const PinholeCamera& c = frame_.camera[side];
  Eigen::Matrix3d k;
  k << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1;
  return k * plane;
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
    case Normalization::kInnerPoints: return sum / static_cast<double>(in_x_.size());
    case Normalization::kNone: return sum;
  }
  return sum;
}

VoteCounts FitnessEvaluator::CountFast(int side, const Eigen::Matrix3d& h) const {
  const int width = frame_.hue[side].cols, height = frame_.hue[side].rows;
  const uint32_t* codes = pixel_code_[side].data();
  const double h00 = h(0, 0), h01 = h(0, 1), h02 = h(0, 2), h10 = h(1, 0), h11 = h(1, 1),
               h12 = h(1, 2), h20 = h(2, 0), h21 = h(2, 1), h22 = h(2, 2);
  const double max_u = width - 0.5, max_v = height - 0.5;
  // Branch-free loops: every point computes an index (0 when outside) and adds 0/1 to counters.
  int inside_in = 0, match = 0, background_in = 0;
  const size_t n_in = in_x_.size();
  for (size_t i = 0; i < n_in; ++i) {
    const double x = in_x_[i], y = in_y_[i];
    const double w = h20 * x + h21 * y + h22;
    const double u = (h00 * x + h01 * y + h02) / w;
    const double v = (h10 * x + h11 * y + h12) / w;
    const bool inside = (w > 0) & (u >= -0.5) & (u < max_u) & (v >= -0.5) & (v < max_v);
    const int column = inside ? static_cast<int>(u + 0.5) : 0;
    const int row = inside ? static_cast<int>(v + 0.5) : 0;
    const uint32_t code = codes[row * width + column];
    const int hue = static_cast<int>(code & kHueMask);
    int d = hue - in_hue_[i];
    d = d < 0 ? -d : d;
    d = d > kHueTenthsPerTurn / 2 ? kHueTenthsPerTurn - d : d;
    const bool is_match = inside & ((code & kValidBit) != 0) & (in_hue_[i] >= 0) & (d <= t_match_);
    const bool is_background = inside & !is_match & ((code & kInBackgroundBit) != 0);
    inside_in += inside;
    match += is_match;
    background_in += is_background;
  }
  int inside_out = 0, background_out = 0;
  const size_t n_out = out_x_.size();
  for (size_t i = 0; i < n_out; ++i) {
    const double x = out_x_[i], y = out_y_[i];
    const double w = h20 * x + h21 * y + h22;
    const double u = (h00 * x + h01 * y + h02) / w;
    const double v = (h10 * x + h11 * y + h12) / w;
    const bool inside = (w > 0) & (u >= -0.5) & (u < max_u) & (v >= -0.5) & (v < max_v);
    const int column = inside ? static_cast<int>(u + 0.5) : 0;
    const int row = inside ? static_cast<int>(v + 0.5) : 0;
    const uint32_t code = codes[row * width + column];
    inside_out += inside;
    background_out += inside & ((code & kOutBackgroundBit) != 0);
  }
  VoteCounts n;
  n.in_match = match;
  n.in_background = background_in;
  n.in_other = inside_in - match - background_in;
  n.in_outside = static_cast<int>(n_in) - inside_in;
  n.out_background = background_out;
  n.out_other = inside_out - background_out;
  n.out_outside = static_cast<int>(n_out) - inside_out;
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
    const Eigen::Matrix3d h = Homography(side, hand_from_model);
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
