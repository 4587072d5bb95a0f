// Local refinement of one pose on a smooth objective (the continuous fitness): a derivative-free
// local method from NLopt (Debian libnlopt-cxx-dev) in six local coordinates around the start,
// translation in mm and a rotation vector in degrees about the model's own axes, so that a step
// means the same motion wherever the start is. Why this method: docs/ga.md.
#pragma once

#include <cstdint>
#include <string>

#include "engine/json_reader.h"
#include "engine/optim/optimizer.h"

namespace photomodel {

enum class RefineMethod {
  kBobyqa,      // NLopt LN_BOBYQA: quadratic models of the objective in a trust region
  kNelderMead,  // NLopt LN_NELDERMEAD: the simplex method
  kSubplex,     // NLopt LN_SBPLX: Nelder-Mead on subspaces
};
std::string ToString(RefineMethod m);
RefineMethod RefineMethodFromString(const std::string& name, const std::string& where);

struct RefineOptions {
  RefineMethod method = RefineMethod::kNelderMead;  // measured against the others: docs/ga.md
  double step_mm = 2.0;            // initial step in translation
  double step_deg = 1.0;           // initial step in rotation
  double range_mm = 25.0;          // the refinement stays within this of the start...
  double range_deg = 12.0;         // ... and this rotation
  double tolerance_mm = 0.02;      // stop when a step moves less than this...
  double tolerance_deg = 0.01;     // ... and this
  int max_evaluations = 300;       // per start
  void Validate(const std::string& where) const;
};
Json RefineOptionsToJson(const RefineOptions& o);
RefineOptions RefineOptionsFromJson(const JsonReader& r);

struct RefineResult {
  Pose pose;  // canonical
  double fitness = 0;
  int64_t evaluations = 0;
};

// Maximizes `objective` near `start`; never returns a pose worse than the start.
RefineResult RefinePose(const Objective& objective, const Pose& start, const RefineOptions& options);

}  // namespace photomodel
