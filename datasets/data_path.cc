#include "datasets/data_path.h"

#include <cstdlib>
#include <filesystem>

#include "engine/build_info.h"
#include "engine/error.h"

namespace photomodel {

std::string DataRoot() {
  const char* env = std::getenv("PHOTOMODEL_DATA_DIR");
  if (env != nullptr && *env != '\0') return env;
  return build_info::kSourceDataDir;
}

std::string DataPath(const std::string& relative) {
  const std::string path = DataRoot() + "/" + relative;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(path,
                     "run-time data file not found (set PHOTOMODEL_DATA_DIR to the directory "
                     "holding datasets/)");
  return path;
}

std::string DataRelativePath(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(DataRoot(), ec);
  if (ec) return path;
  const fs::path full = fs::weakly_canonical(path, ec);
  if (ec) return path;
  const fs::path relative = full.lexically_relative(root);
  if (relative.empty() || *relative.begin() == "..") return path;
  return relative.generic_string();
}

}  // namespace photomodel
