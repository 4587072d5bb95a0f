// Texture colours -> spectral reflectance. A 3-function basis is fitted (SVD, uncentred) on the
// 24 ColorChecker and 99 CIE 224:2017 reflectances in datasets/spectra; a texture's sRGB colour is
// mapped to the basis combination whose linear sRGB under D65 equals it (a 3x3 solve), then clamped
// to [0.002, 1] so it is physical. Smooth, natural-looking spectra result, and the same texture
// colour looks different under FL11 and LED-B3 exactly as a real dye would (metamerism included).
#pragma once

#include <Eigen/Core>

#include "datasets/spectrum.h"

namespace photomodel {

class ReflectanceBasis {
 public:
  // The basis fitted on the built-in reflectance sets (computed once, thread-safe).
  static const ReflectanceBasis& Default();

  // Reflectance of an sRGB colour (0-255 per channel, gamma-encoded).
  Spectrum FromSrgb8(double r, double g, double b) const;
  Spectrum FromLinearSrgb(const Eigen::Vector3d& linear_rgb) const;
  // Linear sRGB of a reflectance under D65 (white = 1): the inverse, up to clamping.
  Eigen::Vector3d ToLinearSrgb(const Spectrum& reflectance) const;
  const Spectrum& Basis(int k) const { return basis_[k]; }

 private:
  ReflectanceBasis();
  Spectrum basis_[3];
  Eigen::Matrix3d rgb_from_coefficients_;
  Eigen::Matrix3d coefficients_from_rgb_;
  Spectrum d65_;
  double d65_white_y_ = 1;
};

}  // namespace photomodel
