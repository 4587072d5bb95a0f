#include "datasets/colorimetry.h"

#include <Eigen/LU>
#include <cmath>

#include "engine/error.h"

namespace photomodel {

const ColorMatchingFunctions& Cie1931() {
  static const ColorMatchingFunctions cmf = [] {
    const SpectralTable& t = BuiltinTable("cie1931_2deg_cmf_1nm.csv");
    return ColorMatchingFunctions{t.Get("xbar"), t.Get("ybar"), t.Get("zbar")};
  }();
  return cmf;
}

Eigen::Vector3d SpectrumToXyz(const Spectrum& s) {
  const ColorMatchingFunctions& c = Cie1931();
  return Eigen::Vector3d(Integrate(s, c.xbar), Integrate(s, c.ybar), Integrate(s, c.zbar));
}

Eigen::Vector2d Chromaticity(const Eigen::Vector3d& xyz) {
  const double sum = xyz.sum();
  if (!(sum > 0)) return Eigen::Vector2d(NAN, NAN);
  return Eigen::Vector2d(xyz.x() / sum, xyz.y() / sum);
}

double IlluminanceLux(const Spectrum& irradiance) {
  return kLuminousEfficacyLmPerW * Integrate(irradiance, Cie1931().ybar);
}

Spectrum ScaleToLux(const Spectrum& relative_spd, double lux) {
  const double current = IlluminanceLux(relative_spd);
  if (!(current > 0))
    throw InputError("spectral power distribution", "has no visible power (V-weighted integral 0)");
  return relative_spd * (lux / current);
}

Eigen::Matrix3d XyzFromLinearSrgb() {
  Eigen::Matrix3d m;
  m << 0.4124564, 0.3575761, 0.1804375, 0.2126729, 0.7151522, 0.0721750, 0.0193339, 0.1191920,
      0.9503041;
  return m;
}
Eigen::Matrix3d LinearSrgbFromXyz() { return XyzFromLinearSrgb().inverse(); }

double SrgbToLinear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}
double LinearToSrgb(double v) {
  if (v <= 0) return 0;
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

}  // namespace photomodel
