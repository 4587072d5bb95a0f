// Pairs the trials of two runs (or two settings) by pairing key (TrialRecord::pair_key): the
// records of a pair searched the same frame from the same seed (common random numbers).
#pragma once

#include <vector>

#include "engine/batch/trial_record.h"

namespace photomodel {

struct TrialPair {
  const TrialRecord* a = nullptr;
  const TrialRecord* b = nullptr;
};

// Pairs a[i] with the b record of the same pair key and setting; when each side has a single
// setting (one optimizer setting against another), of the same pair key whatever the setting's
// name. Order: a's file order. Unmatched records of either side are left out.
std::vector<TrialPair> PairTrials(const std::vector<const TrialRecord*>& a,
                                  const std::vector<const TrialRecord*>& b);

}  // namespace photomodel
