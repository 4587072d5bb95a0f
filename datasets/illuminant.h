// Light sources as spectral power distributions (SPDs) from data, never RGB guesses.
// Built in by name: CIE A, D65, FL1..FL12 (CIE 15:2004) and LED-B1..B5, LED-BH1, LED-RGB1, LED-V1,
// LED-V2 (CIE 15:2018), all from datasets/spectra; "planck:<kelvin>" and "daylight:<kelvin>"
// (datasets/natural_light.h); any other SPD from a CSV file
// ("path.csv" for its first spectrum column, "path.csv:COLUMN" for a named one).
#pragma once

#include <string>
#include <vector>

#include "datasets/spectrum.h"

namespace photomodel {

std::vector<std::string> BuiltinIlluminantNames();
// Relative SPD by built-in name or CSV path (relative paths resolved against `base_dir`).
// Throws InputError naming `where`, with the nearest built-in name when it looks like a typo.
Spectrum LoadIlluminant(const std::string& name_or_path, const std::string& where,
                        const std::string& base_dir = "");

// The experiment-level light-source names and the SPD each means by default:
//   "fluorescent" -> FL11 (narrow-band triphosphor, 4000 K: the common office/lab tube in Japan)
//   "led"         -> LED-B3 (phosphor-converted blue-pump white LED, ~4100 K)
// Other names are looked up as built-in SPD names or CSV paths.
std::string DefaultSpdForLightSource(const std::string& light_source);

}  // namespace photomodel
