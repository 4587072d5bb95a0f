#include "engine/batch/manifest.h"

#include <unistd.h>

#include <Eigen/Core>
#include <cstdio>
#include <fstream>
#include <opencv2/core/version.hpp>
#include <thread>

#include "engine/build_info.h"

namespace photomodel {

std::string CpuModelName() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    size_t start = colon + 1;
    while (start < line.size() && line[start] == ' ') ++start;
    return line.substr(start);
  }
  return "unknown";
}

std::string HostName() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof(buffer) - 1) != 0) return "unknown";
  return buffer;
}

std::string HexHash(uint64_t hash) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

Json ProvenanceJson() {
  const std::string eigen = std::to_string(EIGEN_WORLD_VERSION) + "." +
                            std::to_string(EIGEN_MAJOR_VERSION) + "." +
                            std::to_string(EIGEN_MINOR_VERSION);
  const std::string json = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                           std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                           std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  return Json{{"program", "photomodel"},
              {"version", build_info::kVersion},
              {"git_commit", build_info::GitCommit()},
              {"compiler", build_info::kCompiler},
              {"build_type", build_info::kBuildType},
              {"libraries", {{"opencv", CV_VERSION}, {"eigen", eigen}, {"nlohmann_json", json}}},
              {"host", HostName()},
              {"cpu", CpuModelName()},
              {"hardware_threads", std::thread::hardware_concurrency()}};
}

}  // namespace photomodel
