// Section "Time per trial": wall and CPU seconds of the search, per setting and light source.
#pragma once

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

Section BuildTimingSection(const ReportContext& context);

}  // namespace photomodel
