#include "datasets/reflectance_basis.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>

#include "datasets/colorimetry.h"
#include "datasets/illuminant.h"

namespace photomodel {

const ReflectanceBasis& ReflectanceBasis::Default() {
  static const ReflectanceBasis basis;
  return basis;
}

ReflectanceBasis::ReflectanceBasis() {
  std::vector<const Spectrum*> samples;
  const SpectralTable& checker = BuiltinTable("colorchecker_n_ohta_iso17321_reflectance.csv");
  const SpectralTable& ces = BuiltinTable("cie224_2017_ces99_reflectance_5nm.csv");
  for (const auto& s : checker.spectra) samples.push_back(&s);
  for (const auto& s : ces.spectra) samples.push_back(&s);
  Eigen::MatrixXd data(kSpectrumSamples, static_cast<int>(samples.size()));
  for (int j = 0; j < data.cols(); ++j)
    for (int i = 0; i < kSpectrumSamples; ++i) data(i, j) = (*samples[j])[i];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(data, Eigen::ComputeThinU);
  for (int k = 0; k < 3; ++k) {
    // The first singular vector is all of one sign: make it positive.
    const double sign = (k == 0 && svd.matrixU().col(0).sum() < 0) ? -1.0 : 1.0;
    for (int i = 0; i < kSpectrumSamples; ++i) basis_[k][i] = sign * svd.matrixU()(i, k);
  }
  d65_ = LoadIlluminant("D65", "reflectance basis");
  d65_white_y_ = SpectrumToXyz(d65_).y();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d xyz = SpectrumToXyz(d65_ * basis_[k]) / d65_white_y_;
    rgb_from_coefficients_.col(k) = LinearSrgbFromXyz() * xyz;
  }
  coefficients_from_rgb_ = rgb_from_coefficients_.inverse();
}

Spectrum ReflectanceBasis::FromLinearSrgb(const Eigen::Vector3d& linear_rgb) const {
  const Eigen::Vector3d c = coefficients_from_rgb_ * linear_rgb;
  Spectrum r;
  for (int i = 0; i < kSpectrumSamples; ++i)
    r[i] = std::clamp(c[0] * basis_[0][i] + c[1] * basis_[1][i] + c[2] * basis_[2][i], 0.002, 1.0);
  return r;
}

Spectrum ReflectanceBasis::FromSrgb8(double r, double g, double b) const {
  return FromLinearSrgb(
      Eigen::Vector3d(SrgbToLinear(r / 255.0), SrgbToLinear(g / 255.0), SrgbToLinear(b / 255.0)));
}

Eigen::Vector3d ReflectanceBasis::ToLinearSrgb(const Spectrum& reflectance) const {
  return LinearSrgbFromXyz() * SpectrumToXyz(d65_ * reflectance) / d65_white_y_;
}

}  // namespace photomodel
