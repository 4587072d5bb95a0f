// `photomodel report`: a run directory -> index.html, report.md, tables/*.csv,
// figures/*.{png,svg,dat,gp}, bop_results.csv.
#pragma once

#include <string>
#include <vector>

#include "reports/paper_tables.h"
#include "reports/report_document.h"
#include "reports/run_reader.h"

namespace photomodel {

// The report as data. `paper` may be null (no side-by-side values, claims not testable against
// the paper); `gnuplot` says whether figures will be drawn (only affects the summary wording).
ReportDocument BuildReport(const RunData& run, const PaperTables* paper, bool gnuplot);

// Reads `run_dir`, writes the report into `out_dir` (empty: RUN_DIR/report). Figures are drawn
// when gnuplot runs; otherwise the report says they were skipped and keeps their data and
// scripts. `sections` (section ids, e.g. {"findings", "claims"}; empty: all) chooses what the
// report includes. Throws InputError on a malformed run directory, an unknown section id or an
// unwritable output.
void WriteReport(const std::string& run_dir, const std::string& out_dir,
                 const std::vector<std::string>& sections = {});

}  // namespace photomodel
