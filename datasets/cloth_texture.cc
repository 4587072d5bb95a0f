#include "datasets/cloth_texture.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/rng.h"

namespace photomodel {
namespace {

constexpr int kMarginTexels = 8;

using Polygon = std::vector<cv::Point>;

// Outline polygons in the unit square (x right, y down), scaled to the texture.
std::vector<std::vector<cv::Point2d>> UnitOutline(ClothShape shape) {
  switch (shape) {
    case ClothShape::kShirt:
      return {{{0.27, 0.0},
               {0.40, 0.0},
               {0.5, 0.06},
               {0.60, 0.0},
               {0.73, 0.0},
               {1.0, 0.20},
               {0.90, 0.40},
               {0.76, 0.32},
               {0.76, 1.0},
               {0.24, 1.0},
               {0.24, 0.32},
               {0.10, 0.40},
               {0.0, 0.20}}};
    case ClothShape::kLongSleeve:
      return {{{0.30, 0.0},
               {0.42, 0.0},
               {0.5, 0.05},
               {0.58, 0.0},
               {0.70, 0.0},
               {0.86, 0.10},
               {1.0, 0.80},
               {0.90, 0.83},
               {0.73, 0.30},
               {0.73, 1.0},
               {0.27, 1.0},
               {0.27, 0.30},
               {0.10, 0.83},
               {0.0, 0.80},
               {0.14, 0.10}}};
    case ClothShape::kTrousers:
      return {{{0.05, 0.0},
               {0.95, 0.0},
               {1.0, 1.0},
               {0.58, 1.0},
               {0.5, 0.25},
               {0.42, 1.0},
               {0.0, 1.0}}};
    case ClothShape::kShorts:
      return {{{0.05, 0.0},
               {0.95, 0.0},
               {1.0, 1.0},
               {0.56, 1.0},
               {0.5, 0.45},
               {0.44, 1.0},
               {0.0, 1.0}}};
    case ClothShape::kTowel:
      return {{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}};
    case ClothShape::kSkirt:
      return {{{0.22, 0.0}, {0.78, 0.0}, {1.0, 1.0}, {0.0, 1.0}}};
  }
  return {};
}

// Trim regions (sleeves, waistband) drawn in the trim colour, also in the unit square.
std::vector<std::vector<cv::Point2d>> UnitTrim(ClothShape shape) {
  switch (shape) {
    case ClothShape::kShirt:
      return {{{0.27, 0.0}, {0.0, 0.20}, {0.10, 0.40}, {0.24, 0.32}},
              {{0.73, 0.0}, {1.0, 0.20}, {0.90, 0.40}, {0.76, 0.32}}};
    case ClothShape::kLongSleeve:
      return {{{0.0, 0.80}, {0.10, 0.83}, {0.12, 0.77}, {0.02, 0.74}},
              {{1.0, 0.80}, {0.90, 0.83}, {0.88, 0.77}, {0.98, 0.74}},
              {{0.27, 0.96}, {0.73, 0.96}, {0.73, 1.0}, {0.27, 1.0}}};
    case ClothShape::kTrousers:
    case ClothShape::kShorts:
    case ClothShape::kSkirt:
      return {{{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.06}, {0.0, 0.06}}};
    case ClothShape::kTowel:
      return {{{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.03}, {0.0, 0.03}},
              {{0.0, 0.97}, {1.0, 0.97}, {1.0, 1.0}, {0.0, 1.0}}};
  }
  return {};
}

std::vector<Polygon> Scale(const std::vector<std::vector<cv::Point2d>>& unit,
                           const cv::Size2d& size) {
  std::vector<Polygon> out;
  for (const auto& poly : unit) {
    Polygon p;
    for (const auto& q : poly)
      p.emplace_back(static_cast<int>(std::lround(kMarginTexels + q.x * size.width)),
                     static_cast<int>(std::lround(kMarginTexels + q.y * size.height)));
    out.push_back(p);
  }
  return out;
}

cv::Scalar Rgb(const cv::Vec3b& c) { return cv::Scalar(c[0], c[1], c[2]); }

void DrawPattern(const ClothSpec& spec, cv::Mat& rgb) {
  const PatternSpec& p = spec.pattern;
  if (p.kind == PatternKind::kSolid || p.colors.empty()) return;
  cv::Mat layer = rgb.clone();
  const double y0 = kMarginTexels + p.region_from * spec.size_mm.height;
  const double y1 = kMarginTexels + p.region_to * spec.size_mm.height;
  const double angle = p.angle_deg * M_PI / 180.0;
  const double ca = std::cos(angle), sa = std::sin(angle);
  if (p.kind == PatternKind::kStripes || p.kind == PatternKind::kChecks) {
    for (int y = 0; y < rgb.rows; ++y) {
      for (int x = 0; x < rgb.cols; ++x) {
        // Coordinate across the stripes (angle 0: horizontal stripes, varying with y).
        const double u = -sa * x + ca * y, v = ca * x + sa * y;
        const double pu = std::fmod(std::fmod(u, p.period_mm) + p.period_mm, p.period_mm);
        const double pv = std::fmod(std::fmod(v, p.period_mm) + p.period_mm, p.period_mm);
        const int band = static_cast<int>(std::floor(u / p.period_mm));
        const int band_v = static_cast<int>(std::floor(v / p.period_mm));
        const size_t n = p.colors.size();
        if (pu < p.width_mm) layer.at<cv::Vec3b>(y, x) = p.colors[((band % n) + n) % n];
        if (p.kind == PatternKind::kChecks && pv < p.width_mm) {
          const cv::Vec3b c = p.colors[((band_v % n) + n) % n];
          cv::Vec3b& t = layer.at<cv::Vec3b>(y, x);
          if (pu < p.width_mm) {
            for (int k = 0; k < 3; ++k) t[k] = static_cast<uint8_t>((t[k] + c[k]) / 2);  // crossing
          } else {
            t = c;
          }
        }
      }
    }
  } else if (p.kind == PatternKind::kDots) {
    int i = 0;
    for (double y = y0 + p.period_mm / 2; y < y1; y += p.period_mm, ++i)
      for (double x = kMarginTexels + (i % 2 ? p.period_mm : p.period_mm / 2);
           x < kMarginTexels + spec.size_mm.width; x += p.period_mm)
        cv::circle(layer, cv::Point(static_cast<int>(x), static_cast<int>(y)),
                   static_cast<int>(p.width_mm / 2),
                   Rgb(p.colors[(i + static_cast<int>(x)) % p.colors.size()]), cv::FILLED,
                   cv::LINE_AA);
  } else if (p.kind == PatternKind::kPrint) {
    // A colourful all-over print: blobs (ellipses) of palette colours, seeded by the id.
    Rng rng(HashString("print/" + spec.id));
    const double area = spec.size_mm.width * (y1 - y0);
    const int blobs = static_cast<int>(2.5 * area / (p.period_mm * p.period_mm));
    for (int b = 0; b < blobs; ++b) {
      const cv::Point center(
          static_cast<int>(rng.Uniform(kMarginTexels, kMarginTexels + spec.size_mm.width)),
          static_cast<int>(rng.Uniform(y0, y1)));
      const cv::Size axes(static_cast<int>(rng.Uniform(0.3, 0.7) * p.period_mm),
                          static_cast<int>(rng.Uniform(0.2, 0.5) * p.period_mm));
      cv::ellipse(layer, center, axes, rng.Uniform(0, 180), 0, 360,
                  Rgb(p.colors[rng.Below(p.colors.size())]), cv::FILLED, cv::LINE_AA);
    }
  }
  // Only inside the pattern's vertical region.
  const cv::Rect region(0, static_cast<int>(y0), rgb.cols, std::max(0, static_cast<int>(y1 - y0)));
  layer(region & cv::Rect(0, 0, rgb.cols, rgb.rows))
      .copyTo(rgb(region & cv::Rect(0, 0, rgb.cols, rgb.rows)));
}

void DrawLogo(const ClothSpec& spec, const LogoSpec& logo, cv::Mat& rgb) {
  const cv::Point2d c(kMarginTexels + logo.center_frac.x * spec.size_mm.width,
                      kMarginTexels + logo.center_frac.y * spec.size_mm.height);
  const double w = logo.size_mm.width / 2, h = logo.size_mm.height / 2;
  const cv::Scalar color = Rgb(logo.color);
  switch (logo.shape) {
    case LogoShape::kCircle:
      cv::ellipse(rgb, cv::Point(c), cv::Size(static_cast<int>(w), static_cast<int>(h)), 0, 0, 360,
                  color, cv::FILLED, cv::LINE_AA);
      break;
    case LogoShape::kRectangle:
      cv::rectangle(rgb, cv::Point(static_cast<int>(c.x - w), static_cast<int>(c.y - h)),
                    cv::Point(static_cast<int>(c.x + w), static_cast<int>(c.y + h)), color,
                    cv::FILLED);
      break;
    case LogoShape::kTriangle: {
      Polygon p{cv::Point(static_cast<int>(c.x), static_cast<int>(c.y - h)),
                cv::Point(static_cast<int>(c.x + w), static_cast<int>(c.y + h)),
                cv::Point(static_cast<int>(c.x - w), static_cast<int>(c.y + h))};
      cv::fillPoly(rgb, std::vector<Polygon>{p}, color, cv::LINE_AA);
      break;
    }
    case LogoShape::kStar: {
      Polygon p;
      for (int k = 0; k < 10; ++k) {
        const double a = -M_PI / 2 + k * M_PI / 5, rr = k % 2 ? 0.45 : 1.0;
        p.emplace_back(static_cast<int>(c.x + rr * w * std::cos(a)),
                       static_cast<int>(c.y + rr * h * std::sin(a)));
      }
      cv::fillPoly(rgb, std::vector<Polygon>{p}, color, cv::LINE_AA);
      break;
    }
  }
}

}  // namespace

PlanarCloth GenerateClothTexture(const ClothSpec& spec) {
  const int width = static_cast<int>(std::ceil(spec.size_mm.width)) + 2 * kMarginTexels;
  const int height = static_cast<int>(std::ceil(spec.size_mm.height)) + 2 * kMarginTexels;
  cv::Mat rgb(height, width, CV_8UC3, Rgb(spec.body_color));
  cv::Mat alpha(height, width, CV_8U, cv::Scalar(0));
  cv::fillPoly(alpha, Scale(UnitOutline(spec.shape), spec.size_mm), cv::Scalar(255), cv::LINE_AA);
  DrawPattern(spec, rgb);
  cv::fillPoly(rgb, Scale(UnitTrim(spec.shape), spec.size_mm), Rgb(spec.trim_color), cv::LINE_AA);
  for (const auto& logo : spec.logos) DrawLogo(spec, logo, rgb);
  PlanarCloth cloth;
  cloth.mm_per_texel = 1.0;
  std::vector<cv::Mat> planes;
  cv::split(rgb, planes);
  planes.push_back(alpha);
  cv::merge(planes, cloth.texture_rgba);
  return cloth;
}

}  // namespace photomodel
