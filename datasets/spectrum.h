// Spectra on the simulator's one wavelength grid: 380-780 nm in 5 nm steps (81 samples), and
// spectral CSV tables (first column wavelength in nm, one named column per spectrum).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace photomodel {

inline constexpr double kMinWavelengthNm = 380.0;
inline constexpr double kWavelengthStepNm = 5.0;
inline constexpr int kSpectrumSamples = 81;  // 380, 385, ..., 780 nm

double WavelengthNm(int index);

// Samples on the grid; the unit depends on use (relative power, W/m^2/nm, reflectance 0-1, ...).
struct Spectrum {
  std::array<double, kSpectrumSamples> values{};

  static Spectrum Constant(double value);
  double operator[](int i) const { return values[i]; }
  double& operator[](int i) { return values[i]; }
  Spectrum& operator*=(double s);
  Spectrum operator*(double s) const;
  Spectrum operator*(const Spectrum& other) const;  // sample-wise
  Spectrum operator+(const Spectrum& other) const;
  double Max() const;
};

// Sum over the grid of a * b * step (a Riemann integral in nm).
double Integrate(const Spectrum& a, const Spectrum& b);
double Integrate(const Spectrum& a, const Spectrum& b, const Spectrum& c);

// A CSV of spectra resampled onto the grid (linear interpolation; outside the file's range the
// values are 0). Throws InputError naming the file and line on malformed content.
struct SpectralTable {
  std::string source;
  std::vector<std::string> names;  // column names after the wavelength column
  std::vector<Spectrum> spectra;   // one per name
  // Throws InputError listing the available names if `name` is not a column.
  const Spectrum& Get(const std::string& name) const;
};
SpectralTable ReadSpectralCsv(const std::string& path);
// A table of the project data (datasets/spectra/<file>), read once and cached.
const SpectralTable& BuiltinTable(const std::string& file);

}  // namespace photomodel
