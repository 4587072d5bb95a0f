// Full search over slices of the pose space: the fitness distributions of the paper's Figs. 12-23.
#pragma once

#include <string>
#include <vector>

#include "engine/optim/optimizer.h"
#include "engine/pose.h"

namespace photomodel {

struct Axis {
  double start = 0, stop = 0, step = 1;  // inclusive of stop when it falls on the grid
  std::vector<double> Values() const;
  size_t Count() const;  // of Values(), without making them
  void Validate(const std::string& where) const;
};

// Each axis has at most a million samples, and so has an x-y grid: 952381 x 952381 points would
// pass the per-axis cap and never end.
inline constexpr double kMaxGridSamples = 1e6;
// Validates both axes and their product.
void ValidateGrid(const Axis& x, const Axis& y, const std::string& where);

// values[iy][ix] = F(x = x_axis[ix], y = y_axis[iy], rest of `base`).
struct XyScan {
  std::vector<double> x_mm, y_mm;
  std::vector<std::vector<double>> values;
  Pose base;
};
XyScan ScanXy(const Objective& objective, const Pose& base, const Axis& x_mm, const Axis& y_mm);

enum class RotationAxis { kZ, kX, kY };  // about the hand's axes; z is the optical axis
std::string ToString(RotationAxis axis);
RotationAxis RotationAxisFromString(const std::string& name, const std::string& where);

// F as `base` is rotated by each angle about `axis` (through the model origin).
struct AngleScan {
  RotationAxis axis = RotationAxis::kZ;
  std::vector<double> angle_deg;
  std::vector<double> values;
  Pose base;
};
AngleScan ScanAngle(const Objective& objective, const Pose& base, RotationAxis axis,
                    const Axis& angle_deg);

Json XyScanToJson(const XyScan& scan);
Json AngleScanToJson(const AngleScan& scan);
std::string XyScanToCsv(const XyScan& scan);      // x_mm,y_mm,fitness rows
std::string AngleScanToCsv(const AngleScan& scan);  // angle_deg,fitness rows

}  // namespace photomodel
