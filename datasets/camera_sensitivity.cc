#include "datasets/camera_sensitivity.h"

#include <algorithm>
#include <filesystem>

#include "engine/error.h"
#include "engine/json_reader.h"

namespace photomodel {

CameraSensitivity LoadCameraSensitivity(const std::string& name_or_path, const std::string& where,
                                        const std::string& base_dir) {
  const SpectralTable* table = nullptr;
  SpectralTable from_file;
  if (name_or_path == "nikon_d5100") {
    table = &BuiltinTable("camera_Nikon_5100_NPL.csv");
  } else if (name_or_path == "canon_5d_mark_ii") {
    table = &BuiltinTable("camera_Canon_EOS_5D_Mark_II_rawtoaces.csv");
  } else if (name_or_path.find(".csv") != std::string::npos) {
    std::filesystem::path path(name_or_path);
    if (!base_dir.empty() && path.is_relative()) path = std::filesystem::path(base_dir) / path;
    from_file = ReadSpectralCsv(path.string());
    table = &from_file;
  } else {
    std::string message = "unknown camera sensitivity \"" + name_or_path + "\"";
    if (auto near = NearestName(name_or_path, {"nikon_d5100", "canon_5d_mark_ii"}))
      message += " (did you mean \"" + *near + "\"?)";
    throw InputError(
        where,
        message + "; expected nikon_d5100, canon_5d_mark_ii or a CSV path with columns R,G,B");
  }
  CameraSensitivity s;
  s.name = name_or_path;
  s.rgb = {table->Get("R"), table->Get("G"), table->Get("B")};
  const double peak = std::max({s.rgb[0].Max(), s.rgb[1].Max(), s.rgb[2].Max()});
  if (!(peak > 0)) throw InputError(where, "camera sensitivities are all zero");
  for (auto& c : s.rgb) {
    c *= 1.0 / peak;
    for (double& v : c.values) v = std::max(0.0, v);
  }
  return s;
}

}  // namespace photomodel
