// Section "Fitness distributions" (Figs. 12-23): an x-y heat map per cloth, light source and lux
// and angle curves per lux, with the true pose marked (the trials' ground truth for that
// condition, else the scan's base pose), and a table of the peaks.
#pragma once

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

Section BuildDistributionSection(const ReportContext& context);

}  // namespace photomodel
