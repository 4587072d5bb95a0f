#include "reports/distribution_file.h"

#include <cmath>
#include <filesystem>
#include <regex>

#include "engine/error.h"
#include "engine/json_reader.h"
#include "engine/pose_json.h"

namespace photomodel {
namespace {

struct Peak {
  double value = -1e300, x = 0, y = 0;
};

Peak FindPeak(const Distribution& d) {
  Peak p;
  for (size_t iy = 0; iy < d.fitness.size(); ++iy)
    for (size_t ix = 0; ix < d.fitness[iy].size(); ++ix) {
      if (d.fitness[iy][ix] <= p.value) continue;
      p.value = d.fitness[iy][ix];
      if (d.kind == Distribution::Kind::kXy) {
        p.x = d.x_mm[ix];
        p.y = d.y_mm[iy];
      } else {
        p.x = d.angle_deg[ix];
        p.y = 0;
      }
    }
  return p;
}

std::vector<std::vector<double>> ReadGrid(const JsonReader& r, const Json& json, size_t rows,
                                          size_t columns) {
  if (!json.contains("fitness")) r.Fail("fitness", "missing required field");
  const Json& fitness = json["fitness"];
  if (!fitness.is_array() || fitness.size() != rows)
    r.Fail("fitness",
           "expected an array of " + std::to_string(rows) + " rows (one per y_mm value)");
  std::vector<std::vector<double>> grid;
  for (size_t iy = 0; iy < rows; ++iy) {
    const std::string key = "fitness[" + std::to_string(iy) + "]";
    const Json& row = fitness[iy];
    if (!row.is_array() || row.size() != columns)
      r.Fail(key, "expected " + std::to_string(columns) + " numbers (one per x_mm value)");
    std::vector<double> values;
    for (size_t ix = 0; ix < columns; ++ix) {
      if (!row[ix].is_number())
        r.Fail(key + "[" + std::to_string(ix) + "]", "expected a number, got " + row[ix].dump());
      values.push_back(row[ix].get<double>());
    }
    grid.push_back(std::move(values));
  }
  return grid;
}

}  // namespace

double Distribution::PeakValue() const { return FindPeak(*this).value; }
double Distribution::PeakX() const { return FindPeak(*this).x; }
double Distribution::PeakY() const { return FindPeak(*this).y; }

std::optional<DistributionName> ParseDistributionName(const std::string& file_name) {
  static const std::regex pattern(
      R"(^(.+)_([^_]+)_([0-9]+(?:\.[0-9]+)?)lx_(xy|angle_(x|y|z))\.json$)");
  std::smatch m;
  if (!std::regex_match(file_name, m, pattern)) return std::nullopt;
  DistributionName n;
  n.cloth = m[1];
  n.light_source = m[2];
  n.lux = std::stod(m[3]);
  n.xy = m[4] == "xy";
  n.axis = n.xy ? "" : std::string(m[5]);
  return n;
}

Distribution ReadDistributionFile(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  const auto parsed = ParseDistributionName(name);
  if (!parsed)
    throw InputError(path,
                     "file name does not match <cloth>_<light>_<lux>lx_xy.json or "
                     "<cloth>_<light>_<lux>lx_angle_<z|x|y>.json");
  const Json json = ReadJsonFile(path);
  const JsonReader r(json, path);
  r.RequireObject();
  Distribution d;
  d.cloth = parsed->cloth;
  d.light_source = parsed->light_source;
  d.lux = parsed->lux;
  d.axis = parsed->axis;
  d.file = name;
  d.kind = parsed->xy ? Distribution::Kind::kXy : Distribution::Kind::kAngle;
  const std::string expected_kind = parsed->xy ? "xy" : "angle";
  const std::string kind = r.String("kind");
  if (kind != expected_kind)
    r.Fail("kind",
           "\"" + kind + "\" contradicts the file name, expected \"" + expected_kind + "\"");
  if (r.Has("base_pose")) d.base_pose = PoseFromJson(r.Child("base_pose"));
  // The runner also writes the condition into the file (engine/batch/distributions.cc); it wins
  // over the file name, which is ambiguous for cloth ids with underscores.
  d.cloth = r.String("cloth", d.cloth);
  d.light_source = r.String("light_source", d.light_source);
  d.lux = r.NumberIn("lux", 0, NAN, d.lux);
  d.base_kind = r.String("base", "");
  d.frame = r.String("frame", "");
  static const std::regex repeat_suffix(R"(/r([0-9]{1,9})$)");
  if (std::smatch m; std::regex_search(d.frame, m, repeat_suffix)) d.repeat = std::stoi(m[1]);
  if (r.Has("fitness_at_base")) d.fitness_at_base = r.Number("fitness_at_base");
  if (d.kind == Distribution::Kind::kXy) {
    d.x_mm = r.NumberArray("x_mm");
    d.y_mm = r.NumberArray("y_mm");
    d.fitness = ReadGrid(r, json, d.y_mm.size(), d.x_mm.size());
  } else {
    const std::string axis = r.String("axis");
    if (axis != d.axis)
      r.Fail("axis", "\"" + axis + "\" contradicts the file name, expected \"" + d.axis + "\"");
    d.angle_deg = r.NumberArray("angle_deg");
    d.fitness.push_back(r.NumberArray("fitness", d.angle_deg.size()));
  }
  return d;
}

}  // namespace photomodel
