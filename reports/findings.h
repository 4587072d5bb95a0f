// The findings box that opens a report: what the run shows in 5-8 lines, each with its numbers
// and 95% intervals; for a settings benchmark, the ranking with its tied groups right after.
#pragma once

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

Section BuildFindingsSection(const ReportContext& context);

}  // namespace photomodel
