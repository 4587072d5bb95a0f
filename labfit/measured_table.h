// The measured fitness table a lab is fitted to: one best fitness per (cloth, light source, lux)
// cell. The paper's Tables 1-2 (reports/data/paper_tables.json) or a user's CSV:
//
//   cloth,light_source,lux,fitness
//   No.1,fluorescent,100,1.005
//
// The header names the four columns (any order, nothing else); '#' lines and blank lines are
// skipped; every cell at most once. Errors name the file, the line and the column.
#pragma once

#include <string>

#include "reports/fitness_cells.h"

namespace photomodel {

struct MeasuredTable {
  std::string source;  // the file, for messages and provenance
  FitnessGrid cells;   // value = the measured fitness
};

MeasuredTable ReadPaperFitnessTable(const std::string& paper_tables_json);
MeasuredTable ReadFitnessTableCsv(const std::string& path);
// `text` as the contents of a CSV file named `source` (for tests).
MeasuredTable ParseFitnessTableCsv(const std::string& text, const std::string& source);

}  // namespace photomodel
