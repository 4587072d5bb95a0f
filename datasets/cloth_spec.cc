#include "datasets/cloth_spec.h"

#include <algorithm>
#include <filesystem>

#include "datasets/data_path.h"
#include "datasets/json_array.h"
#include "engine/error.h"

namespace photomodel {
namespace {

template <typename E>
E EnumFromString(const JsonReader& r, const std::string& key,
                 const std::vector<std::pair<const char*, E>>& table, E fallback) {
  if (!r.Has(key)) return fallback;
  const std::string value = r.String(key);
  std::vector<std::string> names;
  for (const auto& [name, e] : table) {
    if (value == name) return e;
    names.push_back(name);
  }
  std::string message = "unknown value \"" + value + "\"";
  if (auto near = NearestName(value, names)) message += " (did you mean \"" + *near + "\"?)";
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  r.Fail(key, message + "; expected one of " + list);
}

const std::vector<std::pair<const char*, ClothShape>> kShapes = {
    {"shirt", ClothShape::kShirt},       {"long_sleeve", ClothShape::kLongSleeve},
    {"trousers", ClothShape::kTrousers}, {"shorts", ClothShape::kShorts},
    {"towel", ClothShape::kTowel},       {"skirt", ClothShape::kSkirt}};
const std::vector<std::pair<const char*, PatternKind>> kPatterns = {
    {"solid", PatternKind::kSolid},
    {"stripes", PatternKind::kStripes},
    {"checks", PatternKind::kChecks},
    {"dots", PatternKind::kDots},
    {"print", PatternKind::kPrint}};
const std::vector<std::pair<const char*, LogoShape>> kLogoShapes = {
    {"circle", LogoShape::kCircle},
    {"rectangle", LogoShape::kRectangle},
    {"triangle", LogoShape::kTriangle},
    {"star", LogoShape::kStar}};

template <typename E>
std::string NameOf(const std::vector<std::pair<const char*, E>>& table, E e) {
  for (const auto& [name, v] : table)
    if (v == e) return name;
  return "?";
}

cv::Vec3b ColorFrom(const JsonReader& r, const std::string& key) {
  const std::vector<double> v = r.NumberArray(key, 3);
  cv::Vec3b c;
  for (int i = 0; i < 3; ++i) {
    if (!(v[i] >= 0 && v[i] <= 255)) r.Fail(key, "expected three sRGB values 0-255");
    c[i] = static_cast<uint8_t>(v[i] + 0.5);
  }
  return c;
}

Json ColorJson(const cv::Vec3b& c) { return Json::array({c[0], c[1], c[2]}); }

}  // namespace

std::string ToString(ClothShape shape) { return NameOf(kShapes, shape); }
std::string ToString(PatternKind kind) { return NameOf(kPatterns, kind); }
std::string ToString(LogoShape shape) { return NameOf(kLogoShapes, shape); }

ClothSpec ClothSpecFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"id", "description", "shape", "size_mm", "body_color", "trim_color",
                       "pattern", "logos", "specular", "shininess", "wrinkle_scale", "symmetric"});
  ClothSpec s;
  s.id = r.String("id");
  s.description = r.String("description", "");
  s.shape = EnumFromString(r, "shape", kShapes, s.shape);
  const std::vector<double> size = r.NumberArray("size_mm", 2);
  if (!(size[0] >= 50 && size[0] <= 2000 && size[1] >= 50 && size[1] <= 2000))
    r.Fail("size_mm", "expected [width, height] in mm, each 50-2000");
  s.size_mm = cv::Size2d(size[0], size[1]);
  s.body_color = ColorFrom(r, "body_color");
  s.trim_color = r.Has("trim_color") ? ColorFrom(r, "trim_color") : s.body_color;
  if (r.Has("pattern")) {
    const JsonReader p = r.Child("pattern");
    p.RejectUnknownKeys({"kind", "colors", "period_mm", "width_mm", "angle_deg", "region"});
    s.pattern.kind = EnumFromString(p, "kind", kPatterns, PatternKind::kSolid);
    if (p.Has("colors")) {
      const JsonReader colors = internal::ArrayMember(p, "colors");
      for (size_t i = 0; i < colors.ArraySize(); ++i) {
        const JsonReader c = colors.Element(i);
        const Json& v = c.json();
        cv::Vec3b color;
        if (!v.is_array() || v.size() != 3) c.Fail("", "expected [r, g, b] with values 0-255");
        for (int k = 0; k < 3; ++k) {
          if (!v[k].is_number() || !(v[k].get<double>() >= 0 && v[k].get<double>() <= 255))
            c.Fail("", "expected [r, g, b] with values 0-255");
          color[k] = static_cast<uint8_t>(v[k].get<double>() + 0.5);
        }
        s.pattern.colors.push_back(color);
      }
    }
    if (s.pattern.kind != PatternKind::kSolid && s.pattern.colors.empty())
      p.Fail("colors", "a non-solid pattern needs at least one colour");
    s.pattern.period_mm = p.NumberIn("period_mm", 2, 1000, s.pattern.period_mm);
    s.pattern.width_mm = p.NumberIn("width_mm", 1, 1000, s.pattern.width_mm);
    s.pattern.angle_deg = p.NumberIn("angle_deg", -180, 180, s.pattern.angle_deg);
    if (p.Has("region")) {
      const std::vector<double> region = p.NumberArray("region", 2);
      if (!(region[0] >= 0 && region[0] < region[1] && region[1] <= 1))
        p.Fail("region", "expected [from, to] fractions of the height, 0 <= from < to <= 1");
      s.pattern.region_from = region[0];
      s.pattern.region_to = region[1];
    }
  }
  if (r.Has("logos")) {
    const JsonReader logos = internal::ArrayMember(r, "logos");
    for (size_t i = 0; i < logos.ArraySize(); ++i) {
      const JsonReader l = logos.Element(i);
      l.RejectUnknownKeys({"shape", "color", "center", "size_mm"});
      LogoSpec logo;
      logo.shape = EnumFromString(l, "shape", kLogoShapes, logo.shape);
      logo.color = ColorFrom(l, "color");
      const std::vector<double> c = l.NumberArray("center", 2);
      if (!(c[0] >= 0 && c[0] <= 1 && c[1] >= 0 && c[1] <= 1))
        l.Fail("center", "expected [x, y] fractions of the cloth's width and height, 0-1");
      logo.center_frac = cv::Point2d(c[0], c[1]);
      const std::vector<double> sz = l.NumberArray("size_mm", 2);
      if (!(sz[0] > 0 && sz[1] > 0)) l.Fail("size_mm", "expected positive [width, height]");
      logo.size_mm = cv::Size2d(sz[0], sz[1]);
      s.logos.push_back(logo);
    }
  }
  s.specular = r.NumberIn("specular", 0, 1, 0.0);
  s.shininess = r.NumberIn("shininess", 1, 1000, s.shininess);
  s.wrinkle_scale = r.NumberIn("wrinkle_scale", 0, 10, s.wrinkle_scale);
  s.symmetric = r.Bool("symmetric", false);
  if (!s.symmetric && s.logos.empty())
    r.Fail("logos",
           "a cloth that is not marked \"symmetric\": true needs at least one logo or patch, "
           "so that a 180-degree rotation does not map it onto itself");
  s.source = r.Where();
  return s;
}

Json ClothSpecToJson(const ClothSpec& s) {
  Json pattern = {
      {"kind", ToString(s.pattern.kind)}, {"colors", Json::array()},
      {"period_mm", s.pattern.period_mm}, {"width_mm", s.pattern.width_mm},
      {"angle_deg", s.pattern.angle_deg}, {"region", {s.pattern.region_from, s.pattern.region_to}}};
  for (const auto& c : s.pattern.colors) pattern["colors"].push_back(ColorJson(c));
  Json logos = Json::array();
  for (const auto& l : s.logos)
    logos.push_back({{"shape", ToString(l.shape)},
                     {"color", ColorJson(l.color)},
                     {"center", {l.center_frac.x, l.center_frac.y}},
                     {"size_mm", {l.size_mm.width, l.size_mm.height}}});
  return Json{{"id", s.id},
              {"description", s.description},
              {"shape", ToString(s.shape)},
              {"size_mm", {s.size_mm.width, s.size_mm.height}},
              {"body_color", ColorJson(s.body_color)},
              {"trim_color", ColorJson(s.trim_color)},
              {"pattern", pattern},
              {"logos", logos},
              {"specular", s.specular},
              {"shininess", s.shininess},
              {"wrinkle_scale", s.wrinkle_scale},
              {"symmetric", s.symmetric}};
}

std::vector<std::string> CatalogClothIds() {
  std::vector<std::string> ids;
  for (int i = 1; i <= 12; ++i) ids.push_back("No." + std::to_string(i));
  return ids;
}

ClothSpec LoadClothSpec(const std::string& id_or_path, const std::string& base_dir) {
  std::string path;
  const std::vector<std::string> ids = CatalogClothIds();
  if (std::find(ids.begin(), ids.end(), id_or_path) != ids.end()) {
    path = DataPath("datasets/cloths/" + id_or_path + ".json");
  } else if (id_or_path.find(".json") != std::string::npos) {
    std::filesystem::path p(id_or_path);
    if (!base_dir.empty() && p.is_relative()) p = std::filesystem::path(base_dir) / p;
    path = p.string();
  } else {
    std::string message = "unknown cloth \"" + id_or_path + "\"";
    if (auto near = NearestName(id_or_path, ids)) message += " (did you mean \"" + *near + "\"?)";
    throw InputError("cloth", message + "; expected a catalog id No.1..No.12 or a cloth JSON path");
  }
  const Json json = ReadJsonFile(path, InputKind::kSpec);
  return ClothSpecFromJson(JsonReader(json, path));
}

}  // namespace photomodel
