// One file of RUN_DIR/distributions/: a fitness distribution (Figs. 12-23), named
// <cloth>_<light>_<lux>lx_xy.json or <cloth>_<light>_<lux>lx_angle_<axis>.json and written by
// engine/scan.h XyScanToJson / AngleScanToJson.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/pose.h"

namespace photomodel {

struct Distribution {
  enum class Kind { kXy, kAngle };
  Kind kind = Kind::kXy;
  std::string cloth;
  std::string light_source;
  double lux = 0;
  std::string axis;  // "z", "x" or "y" for angle scans
  std::string file;  // file name inside distributions/
  Pose base_pose;
  // What base_pose is, when the runner says (`base`): "ground_truth" or "best_found"; else "".
  std::string base_kind;
  // The frame the scan was made on (`frame`, "No.3/fluorescent/700lx/r0") and its repeat, and F
  // at the base pose (`fitness_at_base`): F at the true pose when base_kind is "ground_truth".
  // Absent in files written before the runner recorded them.
  std::string frame;
  std::optional<int> repeat;
  std::optional<double> fitness_at_base;
  // kXy: fitness[iy][ix] at (x_mm[ix], y_mm[iy]). kAngle: fitness[0][i] at angle_deg[i].
  std::vector<double> x_mm, y_mm, angle_deg;
  std::vector<std::vector<double>> fitness;

  // Where the distribution peaks: (x, y) in mm for kXy, (angle, 0) for kAngle; and its value.
  double PeakValue() const;
  double PeakX() const;
  double PeakY() const;
};

// The parts of a distribution file name; nullopt if the name does not follow the pattern.
struct DistributionName {
  std::string cloth, light_source, axis;
  double lux = 0;
  bool xy = true;
};
std::optional<DistributionName> ParseDistributionName(const std::string& file_name);

// Reads one file; throws InputError naming the file and field.
Distribution ReadDistributionFile(const std::string& path);

}  // namespace photomodel
