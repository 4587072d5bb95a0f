// Section "Recognition against correctness": fitness >= threshold counts as recognised; with a
// wrong pose (errors beyond the spec's pose tolerance) it is a false recognition. Swept over
// thresholds, so the paper's 0.3 can be judged.
#pragma once

#include <vector>

#include "reports/report_context.h"
#include "reports/report_document.h"

namespace photomodel {

struct RecognitionCounts {
  double threshold = 0;
  size_t true_recognitions = 0;   // recognised, pose correct
  size_t false_recognitions = 0;  // recognised, pose wrong
  size_t missed = 0;              // not recognised, pose correct
  size_t true_rejections = 0;     // not recognised, pose wrong
};

// Over trials whose `correct` is known.
RecognitionCounts CountRecognitions(const std::vector<const TrialRecord*>& trials,
                                    double threshold);

Section BuildRecognitionSection(const ReportContext& context);

}  // namespace photomodel
