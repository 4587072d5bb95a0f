// Section "Tables 1 and 2" and Figs. 10 and 11: best fitness per cloth x lux for each light
// source, mean and sd over trials and the best of trials, beside the paper's values.
#pragma once

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

Section BuildFitnessSection(const ReportContext& context);

// The paper's table number for a light source: 1 fluorescent, 2 LED, 0 otherwise.
int PaperTableNumber(const std::string& light_source);

}  // namespace photomodel
