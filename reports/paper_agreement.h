// Ours against the paper's Tables 1-2, cell by cell: the best of a cell's trials (the paper reports
// one GA result per cell) beside the paper's value; Pearson's r, the RMS difference and the means
// per light source, as a findings line and as a scatter with the y = x line.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

struct PaperCell {
  std::string light_source, cloth;
  double lux = 0;
  double ours = 0, paper = 0;
};

struct PaperLightMeans {
  std::string light_source;
  size_t cells = 0;
  double ours = 0, paper = 0;
};

struct PaperAgreement {
  std::vector<PaperCell> cells;
  double pearson_r = 0;
  double rms = 0;  // root mean square of ours - paper
  double mean_ours = 0, mean_paper = 0;
  std::vector<PaperLightMeans> by_light;  // light sources in the cells' order
};

// The cells of `trials` that the paper's tables have; nullopt without the paper or with fewer
// than 3 such cells (too few for a correlation).
std::optional<PaperAgreement> ComparePaper(const ReportContext& context,
                                           const std::vector<const TrialRecord*>& trials);

// One findings line: cells, r, RMS, means overall and per light source.
std::string PaperAgreementText(const PaperAgreement& agreement);

// The scatter `paper_scatter`: x = the paper's value, y = ours, one colour and marker per light
// source, the y = x line; the caption carries the numbers of PaperAgreementText.
Figure PaperScatterFigure(const PaperAgreement& agreement);

}  // namespace photomodel
