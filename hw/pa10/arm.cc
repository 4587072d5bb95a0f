#include "hw/pa10/arm.h"

#include <cmath>
#include <cstdio>

namespace photomodel {

std::string ToString(MoveOutcome outcome) {
  switch (outcome) {
    case MoveOutcome::kReached:
      return "reached";
    case MoveOutcome::kRejected:
      return "rejected";
    case MoveOutcome::kNoReply:
      return "no reply";
    case MoveOutcome::kAlarm:
      return "alarm";
    case MoveOutcome::kLimitBreach:
      return "limit breach";
    case MoveOutcome::kProtocolError:
      return "protocol error";
    case MoveOutcome::kCommTimeout:
      return "communication timeout";
  }
  return "?";
}

std::string CheckTarget(const Pa10Config& config, const JointVector& target,
                        double speed_fraction) {
  if (!(speed_fraction > 0 && speed_fraction <= 1)) return "speed fraction must be in (0, 1]";
  for (int j = 0; j < kPa10Joints; ++j) {
    if (!std::isfinite(target[j]) || target[j] < config.MinRad(j) || target[j] > config.MaxRad(j)) {
      char text[160];
      std::snprintf(text, sizeof(text), "joint %d target %.3f deg outside [%.1f, %.1f] deg", j + 1,
                    RadToDeg(target[j]), config.limits[j].min_deg, config.limits[j].max_deg);
      return text;
    }
  }
  return "";
}

}  // namespace photomodel
