// ReportDocument -> one self-contained HTML page (inline style, no scripts, no network);
// figures are referenced by relative path (figures/<id>.png, linked to the SVG).
#pragma once

#include <string>

#include "reports/report_document.h"

namespace photomodel {

std::string RenderHtml(const ReportDocument& document);
std::string HtmlEscape(const std::string& text);

}  // namespace photomodel
