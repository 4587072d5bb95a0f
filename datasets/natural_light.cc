#include "datasets/natural_light.h"

#include <cmath>

#include "engine/error.h"

namespace photomodel {
namespace {

constexpr double kSecondRadiationConstantNmK = 1.438776877e7;  // c2 = h c / k_B

double PlanckRadiance(double nm, double kelvin) {
  return 1.0 / (std::pow(nm, 5) * (std::exp(kSecondRadiationConstantNmK / (nm * kelvin)) - 1.0));
}

}  // namespace

Spectrum PlanckSpd(double kelvin) {
  if (!(kelvin > 0)) throw InputError("planck", "expected a temperature > 0 K");
  Spectrum s;
  const double at560 = PlanckRadiance(560.0, kelvin);
  for (int i = 0; i < kSpectrumSamples; ++i) s[i] = PlanckRadiance(WavelengthNm(i), kelvin) / at560;
  return s;
}

Spectrum DaylightSpd(double t) {
  if (!(t >= 4000 && t <= 25000))
    throw InputError("daylight", "expected a correlated colour temperature 4000-25000 K");
  // CIE 15:2004 eqs. 3.3-3.5: the daylight locus and the weights of S1, S2.
  const double x = t <= 7000
                       ? -4.6070e9 / (t * t * t) + 2.9678e6 / (t * t) + 0.09911e3 / t + 0.244063
                       : -2.0064e9 / (t * t * t) + 1.9018e6 / (t * t) + 0.24748e3 / t + 0.237040;
  const double y = -3.000 * x * x + 2.870 * x - 0.275;
  const double m = 0.0241 + 0.2562 * x - 0.7341 * y;
  const double m1 = (-1.3515 - 1.7703 * x + 5.9114 * y) / m;
  const double m2 = (0.0300 - 31.4424 * x + 30.0717 * y) / m;
  const SpectralTable& table = BuiltinTable("cie_daylight_components_S0_S1_S2.csv");
  const Spectrum s = table.Get("S0") + table.Get("S1") * m1 + table.Get("S2") * m2;
  return s * (1.0 / 100.0);  // S0 is 100 at 560 nm, where S1 and S2 are 0
}

std::optional<Spectrum> ParseFormulaSpd(const std::string& text, const std::string& where) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) return std::nullopt;
  const std::string kind = text.substr(0, colon), value = text.substr(colon + 1);
  if (kind != "planck" && kind != "daylight") return std::nullopt;
  size_t used = 0;
  double kelvin = 0;
  try {
    kelvin = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size())
    throw InputError(where, "expected \"" + kind + ":<kelvin>\", got \"" + text + "\"");
  if (kind == "planck") {
    if (!(kelvin >= 1000 && kelvin <= 25000))
      throw InputError(where, "planck: expected a temperature 1000-25000 K, got " + value);
    return PlanckSpd(kelvin);
  }
  if (!(kelvin >= 4000 && kelvin <= 25000))
    throw InputError(where, "daylight: expected a correlated colour temperature 4000-25000 K "
                            "(where CIE 15 defines daylight), got " + value);
  return DaylightSpd(kelvin);
}

}  // namespace photomodel
