// What every section builder reads: the run, the paper's numbers and the report-wide settings.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reports/paper_tables.h"
#include "reports/run_reader.h"

namespace photomodel {

struct ReportContext {
  const RunData* run = nullptr;
  const PaperTables* paper = nullptr;  // null when reports/data/paper_tables.json is missing
  // fitness >= threshold counts as recognised: the spec's recognition_threshold, else the paper's.
  double recognition_threshold = 0.3;
  // C5: largest spread of recognised positions over illuminance that still counts as "does not
  // change": the spec's pose tolerance in mm, else 10 mm.
  double position_tolerance_mm = 10;
  // C6: a distribution peak this close to the truth (or a symmetric turn of it) is at the truth:
  // the spec's pose tolerance in degrees, else 10.
  double rotation_tolerance_deg = 10;
  bool gnuplot = false;  // figures are drawn
};

// First value named `key` anywhere in `json` (depth first, object keys in order), if a number.
std::optional<double> FindNumber(const Json& json, const std::string& key);

ReportContext MakeReportContext(const RunData& run, const PaperTables* paper);

}  // namespace photomodel
