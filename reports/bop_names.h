// Names of BOP results files and datasets (https://bop.felk.cvut.cz; bop_toolkit's
// inout.parse_result_filename). A results file is METHOD_DATASET-SPLIT.csv: the toolkit takes the
// text before the first '.' as the result name, splits it at '_' (METHOD is the first part,
// DATASET-SPLIT the second) and DATASET-SPLIT at '-'. So METHOD may hold '-' but neither '_' nor
// '.', DATASET and SPLIT hold none of '_', '-', '.'; and since the toolkit's scripts take a
// comma-separated list of file names, no name here holds ','. These tokens use [A-Za-z0-9-] only.
#pragma once

#include <string>
#include <vector>

namespace photomodel {

// The split every exported results file names: the run's frames are BOP test images.
inline constexpr const char* kBopSplit = "test";

// True for a non-empty run of ASCII letters and digits: a valid DATASET (or SPLIT).
bool IsBopDatasetName(const std::string& name);
// Throws InputError naming `where` unless IsBopDatasetName(name).
void ValidateBopDatasetName(const std::string& name, const std::string& where);
// The default DATASET for a run: the experiment name's letters and digits, lower-cased;
// "photomodel" when that leaves nothing.
std::string DefaultBopDatasetName(const std::string& experiment_name);

// One METHOD per setting, in the given order: "photomodel-" + the setting's name with every run of
// characters other than letters and digits turned into one '-' ("population=30,mutation_rate=0.01"
// -> "photomodel-population-30-mutation-rate-0-01"); settings whose names map to the same text
// (or to nothing) get "-s<1-based index>" appended, so the methods stay distinct.
std::vector<std::string> BopMethodNames(const std::vector<std::string>& settings);
// METHOD + "-trial<k>": the results of trial index k alone.
std::string BopTrialMethodName(const std::string& method, int trial);
// METHOD_DATASET-test.csv.
std::string BopResultFileName(const std::string& method, const std::string& dataset);

}  // namespace photomodel
