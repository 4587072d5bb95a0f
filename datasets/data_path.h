// Where run-time data (datasets/spectra/, datasets/cloths/) is found: $PHOTOMODEL_DATA_DIR when
// set, else the source tree recorded at configure time (engine/build_info.h), never ../shared.
#pragma once

#include <string>

namespace photomodel {

// The data root: a directory that holds datasets/spectra and datasets/cloths.
std::string DataRoot();
// DataRoot() + "/" + relative; throws InputError naming the path if it does not exist.
std::string DataPath(const std::string& relative);

}  // namespace photomodel
