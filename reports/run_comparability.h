// Whether two runs can be compared at all (`report --compare`): the table that opens the
// comparison. Another build, host, job count or optimizer setting is what a CI gate compares and
// is only listed; other frames (dataset hash) or no shared trial ids make paired comparison
// meaningless.
#pragma once

#include <string>
#include <vector>

#include "reports/run_reader.h"

namespace photomodel {

struct ComparabilityRow {
  std::string item;  // "spec hash", "dataset hash", ...
  std::string a, b;
  bool same = true;
  bool blocking = false;  // a difference that makes the comparison meaningless
};

struct Comparability {
  std::vector<ComparabilityRow> rows;
  size_t shared_trials = 0, only_a = 0, only_b = 0;
  bool comparable = true;
  std::vector<std::string> problems;  // why not comparable, one sentence each
};

// `shared_trials`: how many trials PairTrials matched.
Comparability CheckComparability(const RunData& a, const RunData& b, size_t shared_trials);

}  // namespace photomodel
