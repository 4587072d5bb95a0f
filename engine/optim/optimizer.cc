#include "engine/optim/optimizer.h"

#include <cmath>
#include <sstream>

#include "engine/error.h"

namespace photomodel {
namespace {

const char* const kCoordinateNames[] = {"x_mm", "y_mm", "z_mm", "e1", "e2", "e3"};

}  // namespace

SearchSpace SearchSpace::PaperDefault() {
  SearchSpace s;
  s.lower = Pose{-150, -150, 585, -0.2, -0.2, -1.0};
  s.upper = Pose{150, 150, 785, 0.2, 0.2, 1.0};
  return s;
}

bool SearchSpace::Contains(const Pose& pose) const {
  for (int i = 0; i < Pose::kDimensions; ++i)
    if (pose[i] < lower[i] || pose[i] > upper[i]) return false;
  return true;
}

void SearchSpace::RequireContains(const Pose& pose, const std::string& what) const {
  for (int i = 0; i < Pose::kDimensions; ++i) {
    if (pose[i] >= lower[i] && pose[i] <= upper[i]) continue;
    std::ostringstream text;
    text << "the search range excludes it (" << kCoordinateNames[i] << " = " << pose[i]
         << " is outside [" << lower[i] << ", " << upper[i] << "]), so the cloth cannot be found";
    throw InputError(what, text.str());
  }
}

constexpr double kMaxSearchMm = 10000;

void SearchSpace::Validate(const std::string& where) const {
  for (int i = 0; i < Pose::kDimensions; ++i) {
    if (!(lower[i] < upper[i]))
      throw InputError(where + "." + kCoordinateNames[i], "expected lower < upper");
    // Physical bounds: [-1e308, 1e308] is "finite" but its width overflows, and every pose found
    // in it is garbage. The stereo rig sees a few metres at most.
    if (i < 3 && (std::fabs(lower[i]) > kMaxSearchMm || std::fabs(upper[i]) > kMaxSearchMm))
      throw InputError(where + "." + kCoordinateNames[i],
                       "expected a range within -10000 ... 10000 mm (10 m of the hand)");
    if (i >= 3 && (lower[i] < -1 || upper[i] > 1))
      throw InputError(where + "." + kCoordinateNames[i],
                       "quaternion components must lie in [-1, 1]");
  }
  if (upper.z_mm <= 0)
    throw InputError(where + ".z_mm", "the cloth must be in front of the hand (z > 0)");
}

Json SearchSpaceToJson(const SearchSpace& s) {
  Json j;
  for (int i = 0; i < Pose::kDimensions; ++i) j[kCoordinateNames[i]] = {s.lower[i], s.upper[i]};
  return j;
}

SearchSpace SearchSpaceFromJson(const JsonReader& r) {
  r.RejectUnknownKeys({"x_mm", "y_mm", "z_mm", "e1", "e2", "e3"});
  SearchSpace s = SearchSpace::PaperDefault();
  for (int i = 0; i < Pose::kDimensions; ++i) {
    if (!r.Has(kCoordinateNames[i])) continue;
    const auto range = r.NumberArray(kCoordinateNames[i], 2);
    s.lower[i] = range[0];
    s.upper[i] = range[1];
  }
  s.Validate(r.Where());
  return s;
}

std::string ToString(TerminationReason reason) {
  switch (reason) {
    case TerminationReason::kMaxGenerations: return "max_generations";
    case TerminationReason::kStalled: return "stalled";
    case TerminationReason::kTargetReached: return "target_reached";
    case TerminationReason::kMaxEvaluations: return "max_evaluations";
    case TerminationReason::kCallbackStop: return "callback_stop";
    case TerminationReason::kDirect: return "direct";
    case TerminationReason::kNoEstimate: return "no_estimate";
  }
  return "?";
}

}  // namespace photomodel
