// manifest.json of a run directory: provenance of the program, the machine and the inputs.
#pragma once

#include <string>

#include "engine/json_reader.h"

namespace photomodel {

// Program version, git commit, compiler, build type, OpenCV/Eigen/nlohmann versions, host name,
// CPU model (/proc/cpuinfo) and hardware threads.
Json ProvenanceJson();

// The CPU model name from /proc/cpuinfo, or "unknown".
std::string CpuModelName();
std::string HostName();

// 16 hex digits of a 64-bit hash.
std::string HexHash(uint64_t hash);

}  // namespace photomodel
