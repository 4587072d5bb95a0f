// Section "Fitness distributions" (Figs. 12-23): per cloth and light source one x-y figure with a
// panel per lux on one shared viridis colour scale, the trials' estimates, the true pose and the
// peak marked, and one angle figure with a curve per lux and the truth and its declared
// symmetric turns marked; a table of the peaks. Captions name the paper's figure.
#pragma once

#include <string>

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

// The paper's figure of a distribution: Figs. 12-23 show No.2, No.3 and No.11 (in that order),
// fluorescent then LED, x-y then angle; 0 for a cloth or light source the paper does not show.
int PaperDistributionFigure(const std::string& cloth, const std::string& light_source, bool xy);

Section BuildDistributionSection(const ReportContext& context);

}  // namespace photomodel
