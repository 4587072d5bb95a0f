// Spectra defined by a formula instead of a table: a Planckian (blackbody) radiator at a
// temperature, and CIE daylight at a correlated colour temperature (CIE 15:2004 Sect. 3.1, from the
// S0, S1, S2 components in datasets/spectra). Both are relative (1 at 560 nm). Used for ambient
// daylight through a window, for the auto white balance's colour-temperature range and for the
// white-balance presets (FCB-IX11A "Indoor" 3200 K, "Outdoor" 5800 K).
#pragma once

#include <optional>
#include <string>

#include "datasets/spectrum.h"

namespace photomodel {

// Planck's law on the grid, scaled to 1 at 560 nm. `kelvin` > 0.
Spectrum PlanckSpd(double kelvin);
// CIE daylight at `cct_k` in [4000, 25000] K (the range where the CIE defines it); 1 at 560 nm.
Spectrum DaylightSpd(double cct_k);

// "planck:3200" or "daylight:6500" -> the spectrum; std::nullopt for any other text. Throws
// InputError naming `where` for a malformed or out-of-range temperature.
std::optional<Spectrum> ParseFormulaSpd(const std::string& text, const std::string& where);

}  // namespace photomodel
