// OptimizerSummary and FitnessResult as JSON, for CLI output and trial records.
#pragma once

#include "engine/fitness.h"
#include "engine/optim/optimizer.h"

namespace photomodel {

Json VoteCountsToJson(const VoteCounts& counts);
Json FitnessResultToJson(const FitnessResult& result);
// `with_history`: include the best-per-generation history.
Json OptimizerSummaryToJson(const OptimizerSummary& summary, bool with_history);

}  // namespace photomodel
