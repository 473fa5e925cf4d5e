#include "trial/trial_stop.h"

namespace rg {

const char* to_string(TrialStop stop) {
  switch (stop) {
    case TrialStop::kRunning:
      return "running";
    case TrialStop::kFellBeforeLift:
      return "fell_before_lift";
    case TrialStop::kSettled:
      return "settled";
    case TrialStop::kSettleTimeout:
      return "settle_timeout";
    case TrialStop::kTimeLimit:
      return "time_limit";
  }
  return "?";
}

TrialStop decide_trial_stop(const TrialProgress& p) {
  // fell before any lift: the outcome is knocked_over whatever follows
  if (!p.lifted && p.tilted_over) return TrialStop::kFellBeforeLift;
  if (p.finished_at < 0) return TrialStop::kRunning;
  // the controller commands nothing more; an object at rest that nothing of the robot touches
  // stays where it is, so resting, upright and set-down are decided
  if (!p.robot_touches && p.rest_since >= 0 && p.time - p.rest_since >= kRestWindow) {
    return TrialStop::kSettled;
  }
  if (p.time - p.finished_at >= kSettleTime) return TrialStop::kSettleTimeout;
  return TrialStop::kRunning;
}

}  // namespace rg
