// The paper's published numbers (reports/data/paper_tables.json): Tables 1 and 2, the claims
// C1-C6 and the recognition threshold, for side-by-side comparison with a run.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace photomodel {

struct PaperTables {
  std::string source;
  double recognition_threshold = 0.3;
  std::vector<double> lux;
  std::vector<std::string> cloths;
  // fitness[light_source][lux][cloth index]; light sources as in the file ("fluorescent", "led").
  std::map<std::string, std::map<double, std::vector<double>>> fitness;
  std::map<std::string, std::string> claims;  // "C1" -> text
  std::vector<std::string> notes;

  // The paper's best fitness for a cell, if it reports one. Light source names are compared
  // case-insensitively ("LED" == "led").
  std::optional<double> Fitness(const std::string& light_source, double lux,
                                const std::string& cloth) const;
};

// The data directory: $PHOTOMODEL_DATA_DIR if set, else build_info::kSourceDataDir.
std::string DataDir();
std::string PaperTablesPath();
// Throws InputError naming the file and field.
PaperTables ReadPaperTables(const std::string& path);

}  // namespace photomodel
