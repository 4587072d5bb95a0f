// The text a person reads after `photomodel fit-lab`: fitted values, distances before and after
// the fit on the fit and held-out cells, and the claims C1-C4 on the held-out cells, on the whole
// prediction and on the measured table.
#pragma once

#include <string>

#include "labfit/lab_fit.h"

namespace photomodel {

std::string LabFitSummary(const LabFitInput& input, const LabFitResult& result);
std::string LabScoreSummary(const LabFitInput& input, const LabScore& score);
// One line per cell: cloth,light_source,lux,part,measured,start,fitted (part: fit or held_out).
std::string LabFitCellsCsv(const LabFitResult& result);

}  // namespace photomodel
