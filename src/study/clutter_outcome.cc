#include "study/clutter_outcome.h"

namespace rg {

const char* to_string(ClutterOutcome outcome) {
  switch (outcome) {
    case ClutterOutcome::kSuccess:
      return "success";
    case ClutterOutcome::kDropped:
      return "dropped";
    case ClutterOutcome::kMissed:
      return "missed";
    case ClutterOutcome::kFalsePositive:
      return "false_positive";
    case ClutterOutcome::kTimeout:
      return "timeout";
    case ClutterOutcome::kSimFault:
      break;
  }
  return "sim_fault";
}

ClutterOutcome classify_attempt(const ClutterEvidence& e) {
  if (e.sim_fault) return ClutterOutcome::kSimFault;
  if (e.false_positive) return ClutterOutcome::kFalsePositive;
  if (e.in_bin) return ClutterOutcome::kSuccess;
  if (e.grasped) return ClutterOutcome::kDropped;
  if (!e.finished) return ClutterOutcome::kTimeout;
  return ClutterOutcome::kMissed;
}

}  // namespace rg
