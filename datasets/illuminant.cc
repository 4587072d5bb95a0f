#include "datasets/illuminant.h"

#include <filesystem>

#include "datasets/natural_light.h"

#include "engine/error.h"
#include "engine/json_reader.h"

namespace photomodel {
namespace {

struct BuiltinSource {
  const char* file;
  std::vector<std::string> names;
};

const std::vector<BuiltinSource>& Sources() {
  static const std::vector<BuiltinSource> sources = {
      {"cie_illuminant_A.csv", {"A"}},
      {"cie_illuminant_D65.csv", {"D65"}},
      {"cie_illuminants_FL1-FL12.csv",
       {"FL1", "FL2", "FL3", "FL4", "FL5", "FL6", "FL7", "FL8", "FL9", "FL10", "FL11", "FL12"}},
      {"cie_illuminants_LED.csv",
       {"LED-B1", "LED-B2", "LED-B3", "LED-B4", "LED-B5", "LED-BH1", "LED-RGB1", "LED-V1",
        "LED-V2"}},
  };
  return sources;
}

}  // namespace

std::vector<std::string> BuiltinIlluminantNames() {
  std::vector<std::string> names;
  for (const auto& s : Sources()) names.insert(names.end(), s.names.begin(), s.names.end());
  return names;
}

Spectrum LoadIlluminant(const std::string& name_or_path, const std::string& where,
                        const std::string& base_dir) {
  if (auto formula = ParseFormulaSpd(name_or_path, where)) return *formula;
  for (const auto& s : Sources()) {
    for (const auto& n : s.names) {
      if (n != name_or_path) continue;
      const SpectralTable& t = BuiltinTable(s.file);
      // The single-illuminant files name their column "relative_power".
      return t.names.size() == 1 ? t.spectra[0] : t.Get(n);
    }
  }
  const bool looks_like_file =
      name_or_path.find(".csv") != std::string::npos || name_or_path.find('/') != std::string::npos;
  if (!looks_like_file) {
    std::string message = "unknown light spectrum \"" + name_or_path + "\"";
    if (auto near = NearestName(name_or_path, BuiltinIlluminantNames()))
      message += " (did you mean \"" + *near + "\"?)";
    message +=
        "; expected a built-in name (A, D65, FL1..FL12, LED-B1..B5, LED-BH1, LED-RGB1, LED-V1, "
        "LED-V2), \"planck:<kelvin>\", \"daylight:<kelvin>\" or a CSV path";
    throw InputError(where, message);
  }
  std::string path = name_or_path, column;
  const size_t colon = name_or_path.rfind(':');
  if (colon != std::string::npos && colon > name_or_path.rfind(".csv")) {
    path = name_or_path.substr(0, colon);
    column = name_or_path.substr(colon + 1);
  }
  if (!base_dir.empty() && std::filesystem::path(path).is_relative())
    path = (std::filesystem::path(base_dir) / path).string();
  const SpectralTable table = ReadSpectralCsv(path);
  const Spectrum s = column.empty() ? table.spectra.at(0) : table.Get(column);
  if (!(s.Max() > 0)) throw InputError(where, path + ": the spectrum has no positive value");
  return s;
}

std::string DefaultSpdForLightSource(const std::string& light_source) {
  if (light_source == "fluorescent") return "FL11";
  if (light_source == "led") return "LED-B3";
  return light_source;
}

}  // namespace photomodel
