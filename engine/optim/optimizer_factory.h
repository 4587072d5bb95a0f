// Optimizers by name, from JSON settings: {"kind": "ga", ...} or {"kind": "random", ...}.
#pragma once

#include <memory>
#include <vector>
#include <string>

#include "engine/optim/optimizer.h"

namespace photomodel {

std::unique_ptr<Optimizer> MakeOptimizer(const JsonReader& settings);
std::vector<std::string> OptimizerKinds();

}  // namespace photomodel
