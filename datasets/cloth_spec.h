// A cloth of the catalog (datasets/cloths/No.N.json): shape, size, colours, pattern, logos and
// surface (gloss, wrinkles). The texture is generated from it by code (datasets/cloth_texture.h),
// so the catalog is small, reviewable text. Format documented in datasets/README.md.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "engine/json_reader.h"

namespace photomodel {

enum class ClothShape { kShirt, kLongSleeve, kTrousers, kShorts, kTowel, kSkirt };
enum class PatternKind { kSolid, kStripes, kChecks, kDots, kPrint };
enum class LogoShape { kCircle, kRectangle, kTriangle, kStar };

struct PatternSpec {
  PatternKind kind = PatternKind::kSolid;
  std::vector<cv::Vec3b> colors;          // stripe/check/dot colours; print: the palette
  double period_mm = 40;                  // stripe/check/dot spacing; print: blob size
  double width_mm = 12;                   // stripe/check line width; dot diameter
  double angle_deg = 0;                   // 0: horizontal stripes
  double region_from = 0, region_to = 1;  // fraction of the height the pattern covers (top = 0)
};

struct LogoSpec {
  LogoShape shape = LogoShape::kRectangle;
  cv::Vec3b color{255, 255, 255};
  cv::Point2d center_frac{0.6, 0.3};  // in the cloth's bounding box, fractions of width/height
  cv::Size2d size_mm{50, 30};
};

struct ClothSpec {
  std::string id;  // "No.3"
  std::string description;
  ClothShape shape = ClothShape::kShirt;
  cv::Size2d size_mm{300, 320};         // bounding box width x height
  cv::Vec3b body_color{200, 200, 200};  // sRGB 8-bit
  cv::Vec3b trim_color{200, 200, 200};  // sleeves, waistband, hems
  PatternSpec pattern;
  std::vector<LogoSpec> logos;
  double specular = 0.0;       // gloss: Blinn-Phong specular albedo (0: matte)
  double shininess = 10.0;     // Blinn-Phong exponent
  double wrinkle_scale = 1.0;  // multiplies the scene's wrinkle amplitude
  // True when the cloth is plain and symmetric (a 180-degree rotation maps it onto itself): the
  // paper's No.11 is. Every other cloth carries a logo or patch that breaks the symmetry.
  bool symmetric = false;
  std::string source;  // file it was read from
};

ClothSpec ClothSpecFromJson(const JsonReader& reader);
Json ClothSpecToJson(const ClothSpec& spec);
// "No.3" (a catalog id: datasets/cloths/No.3.json) or a path to a cloth JSON file.
ClothSpec LoadClothSpec(const std::string& id_or_path, const std::string& base_dir = "");
// The catalog ids No.1..No.12.
std::vector<std::string> CatalogClothIds();

std::string ToString(ClothShape shape);
std::string ToString(PatternKind kind);
std::string ToString(LogoShape shape);

}  // namespace photomodel
