#include "engine/scan.h"

#include <cmath>
#include <sstream>

#include "engine/error.h"
#include "engine/json_reader.h"

namespace photomodel {

size_t Axis::Count() const {
  return static_cast<size_t>(std::floor((stop - start) / step + 1e-9)) + 1;
}

std::vector<double> Axis::Values() const {
  std::vector<double> v;
  const size_t n = Count();
  for (size_t i = 0; i < n; ++i) v.push_back(start + static_cast<double>(i) * step);
  return v;
}

void Axis::Validate(const std::string& where) const {
  if (!(step > 0) || !std::isfinite(start) || !std::isfinite(stop) || !std::isfinite(step) ||
      stop < start)
    throw InputError(where, "expected start <= stop and step > 0");
  if ((stop - start) / step > kMaxGridSamples) throw InputError(where, "more than a million samples");
}

void ValidateGrid(const Axis& x, const Axis& y, const std::string& where) {
  x.Validate(where + " x axis");
  y.Validate(where + " y axis");
  const double samples = static_cast<double>(x.Count()) * static_cast<double>(y.Count());
  if (samples > kMaxGridSamples)
    throw InputError(where, std::to_string(x.Count()) + " x " + std::to_string(y.Count()) +
                                " = " + NumberText(samples) +
                                " grid points, expected at most a million");
}

XyScan ScanXy(const Objective& objective, const Pose& base, const Axis& x_mm, const Axis& y_mm) {
  ValidateGrid(x_mm, y_mm, "scan grid");
  XyScan scan;
  scan.base = base;
  scan.x_mm = x_mm.Values();
  scan.y_mm = y_mm.Values();
  for (double y : scan.y_mm) {
    std::vector<double> row;
    for (double x : scan.x_mm) {
      Pose p = base;
      p.x_mm = x;
      p.y_mm = y;
      row.push_back(objective(p));
    }
    scan.values.push_back(std::move(row));
  }
  return scan;
}

std::string ToString(RotationAxis axis) {
  switch (axis) {
    case RotationAxis::kZ: return "z";
    case RotationAxis::kX: return "x";
    case RotationAxis::kY: return "y";
  }
  return "?";
}

RotationAxis RotationAxisFromString(const std::string& name, const std::string& where) {
  if (name == "z") return RotationAxis::kZ;
  if (name == "x") return RotationAxis::kX;
  if (name == "y") return RotationAxis::kY;
  throw InputError(where, "unknown rotation axis \"" + name + "\", expected z, x or y");
}

AngleScan ScanAngle(const Objective& objective, const Pose& base, RotationAxis axis,
                    const Axis& angle_deg) {
  angle_deg.Validate("scan angle axis");
  AngleScan scan;
  scan.axis = axis;
  scan.base = base;
  scan.angle_deg = angle_deg.Values();
  const RigidTransform base_transform = PoseToTransform(base);
  const Eigen::Vector3d unit = axis == RotationAxis::kZ   ? Eigen::Vector3d::UnitZ()
                               : axis == RotationAxis::kX ? Eigen::Vector3d::UnitX()
                                                          : Eigen::Vector3d::UnitY();
  for (double a : scan.angle_deg) {
    RigidTransform t = base_transform;
    t.linear() = Eigen::AngleAxisd(a * M_PI / 180.0, unit).toRotationMatrix() * base_transform.linear();
    scan.values.push_back(objective(TransformToPose(t)));
  }
  return scan;
}

namespace {
Json PoseJson(const Pose& p) {
  return Json{{"x_mm", p.x_mm}, {"y_mm", p.y_mm}, {"z_mm", p.z_mm},
              {"e1", p.e1},     {"e2", p.e2},     {"e3", p.e3}};
}
}  // namespace

Json XyScanToJson(const XyScan& s) {
  return Json{{"kind", "xy"}, {"base_pose", PoseJson(s.base)}, {"x_mm", s.x_mm}, {"y_mm", s.y_mm},
              {"fitness", s.values}};
}

Json AngleScanToJson(const AngleScan& s) {
  return Json{{"kind", "angle"}, {"axis", ToString(s.axis)}, {"base_pose", PoseJson(s.base)},
              {"angle_deg", s.angle_deg}, {"fitness", s.values}};
}

std::string XyScanToCsv(const XyScan& s) {
  std::ostringstream out;
  out << "x_mm,y_mm,fitness\n";
  for (size_t iy = 0; iy < s.y_mm.size(); ++iy)
    for (size_t ix = 0; ix < s.x_mm.size(); ++ix)
      out << s.x_mm[ix] << "," << s.y_mm[iy] << "," << s.values[iy][ix] << "\n";
  return out.str();
}

std::string AngleScanToCsv(const AngleScan& s) {
  std::ostringstream out;
  out << "angle_deg,fitness\n";
  for (size_t i = 0; i < s.angle_deg.size(); ++i) out << s.angle_deg[i] << "," << s.values[i] << "\n";
  return out.str();
}

}  // namespace photomodel
