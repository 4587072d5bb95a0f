// CIE 1931 colorimetry on the spectrum grid: XYZ, chromaticity, photometric illuminance, and the
// linear sRGB (D65) primaries used to turn texture colours into reflectances and back.
#pragma once

#include <Eigen/Core>

#include "datasets/spectrum.h"

namespace photomodel {

inline constexpr double kLuminousEfficacyLmPerW = 683.0;

struct ColorMatchingFunctions {
  Spectrum xbar, ybar, zbar;  // ybar = V(lambda)
};
// CIE 1931 2-degree CMFs from datasets/spectra (sampled every 5 nm).
const ColorMatchingFunctions& Cie1931();

// Tristimulus values of a spectral radiance/irradiance (no normalisation).
Eigen::Vector3d SpectrumToXyz(const Spectrum& spectrum);
// Chromaticity (x, y) of an XYZ triple.
Eigen::Vector2d Chromaticity(const Eigen::Vector3d& xyz);
// Illuminance in lux of a spectral irradiance in W/m^2/nm: 683 lm/W * integral(E V dlambda).
double IlluminanceLux(const Spectrum& irradiance_w_m2_nm);
// The spectrum scaled so that IlluminanceLux(result) == lux.
Spectrum ScaleToLux(const Spectrum& relative_spd, double lux);

// Linear sRGB (IEC 61966-2-1, D65 white, Y_white = 1) <-> XYZ.
Eigen::Matrix3d XyzFromLinearSrgb();
Eigen::Matrix3d LinearSrgbFromXyz();
// sRGB transfer function on [0, 1].
double SrgbToLinear(double encoded);
double LinearToSrgb(double linear);

}  // namespace photomodel
