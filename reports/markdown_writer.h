// ReportDocument -> GitHub-flavoured Markdown (report.md, fit for a CI job summary). Figures and
// CSV files are linked by paths relative to the report directory.
#pragma once

#include <string>

#include "reports/report_document.h"

namespace photomodel {

std::string RenderMarkdown(const ReportDocument& document);
std::string MarkdownTable(const Table& table);  // the pipe table alone

}  // namespace photomodel
