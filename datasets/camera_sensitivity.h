// RGB spectral sensitivities of a camera (relative, peak of the three = 1): a measured camera from
// datasets/spectra by name ("nikon_d5100", the default; "canon_5d_mark_ii") or any CSV with three
// columns R, G, B ("path.csv").
#pragma once

#include <array>
#include <string>

#include "datasets/spectrum.h"

namespace photomodel {

struct CameraSensitivity {
  std::string name;
  std::array<Spectrum, 3> rgb;  // relative, max over the three curves = 1
};

CameraSensitivity LoadCameraSensitivity(const std::string& name_or_path, const std::string& where,
                                        const std::string& base_dir = "");

}  // namespace photomodel
