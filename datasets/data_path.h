// Where run-time data (datasets/spectra/, datasets/cloths/) is found: $PHOTOMODEL_DATA_DIR when
// set, else the source tree recorded at configure time (engine/build_info.h), never ../shared.
#pragma once

#include <string>

namespace photomodel {

// The data root: a directory that holds datasets/spectra and datasets/cloths.
std::string DataRoot();
// DataRoot() + "/" + relative; throws InputError naming the path if it does not exist.
std::string DataPath(const std::string& relative);
// `path` relative to the data root when it lies inside it ("reports/data/paper_tables.json"),
// else unchanged: what provenance records, so that a file written in one checkout still names
// the right file in another.
std::string DataRelativePath(const std::string& path);

}  // namespace photomodel
