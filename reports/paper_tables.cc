#include "reports/paper_tables.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "engine/build_info.h"
#include "engine/error.h"
#include "engine/json_reader.h"

namespace photomodel {
namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::optional<double> PaperTables::Fitness(const std::string& light_source, double lux,
                                           const std::string& cloth) const {
  const auto light = fitness.find(Lower(light_source));
  if (light == fitness.end()) return std::nullopt;
  for (const auto& [l, values] : light->second) {
    if (std::abs(l - lux) > 1e-6) continue;
    const auto it = std::find(cloths.begin(), cloths.end(), cloth);
    if (it == cloths.end()) return std::nullopt;
    const size_t i = static_cast<size_t>(it - cloths.begin());
    if (i < values.size()) return values[i];
  }
  return std::nullopt;
}

std::string DataDir() {
  const char* env = std::getenv("PHOTOMODEL_DATA_DIR");
  if (env && *env) return env;
  return build_info::kSourceDataDir;
}

std::string PaperTablesPath() {
  return (std::filesystem::path(DataDir()) / "reports" / "data" / "paper_tables.json").string();
}

PaperTables ReadPaperTables(const std::string& path) {
  const Json json = ReadJsonFile(path);
  const JsonReader r(json, path);
  PaperTables p;
  p.source = r.String("source", "");
  p.recognition_threshold = r.Number("recognition_threshold", 0.3);
  p.lux = r.NumberArray("lux");
  const Json& cloths = json.at("cloths");
  if (!cloths.is_array()) r.Fail("cloths", "expected an array of cloth names");
  for (const auto& c : cloths) {
    if (!c.is_string()) r.Fail("cloths", "expected strings");
    p.cloths.push_back(c.get<std::string>());
  }
  const JsonReader fitness = r.Child("fitness");
  for (const auto& light : json["fitness"].items()) {
    const JsonReader per_lux = fitness.Child(light.key());
    for (const auto& lux : light.value().items()) {
      char* end = nullptr;
      const double value = std::strtod(lux.key().c_str(), &end);
      if (end == lux.key().c_str() || *end != '\0')
        per_lux.Fail(lux.key(), "expected a lux value as key");
      p.fitness[Lower(light.key())][value] = per_lux.NumberArray(lux.key(), p.cloths.size());
    }
  }
  if (r.Has("claims"))
    for (const auto& c : json["claims"].items())
      if (c.value().is_string()) p.claims[c.key()] = c.value().get<std::string>();
  if (r.Has("notes"))
    for (const auto& n : json["notes"])
      if (n.is_string()) p.notes.push_back(n.get<std::string>());
  return p;
}

}  // namespace photomodel
