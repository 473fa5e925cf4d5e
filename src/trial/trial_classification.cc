#include "trial/trial_classification.h"

namespace rg {

TrialOutcome classify_trial(const TrialEvidence& e) {
  if (e.sim_fault) return TrialOutcome::kSimFault;
  if (e.fell_before_lift) return TrialOutcome::kKnockedOver;
  if (e.released && e.lifted && e.in_hand_at_release) return TrialOutcome::kSuccess;
  // carried, or held and lifting when it slipped out: lost before the place
  if (e.lifted || e.grasped) return TrialOutcome::kDropped;
  if (!e.finished) return TrialOutcome::kTimeout;
  return e.upright ? TrialOutcome::kMissed : TrialOutcome::kKnockedOver;
}

bool set_down_after(const TrialEvidence& e) {
  return classify_trial(e) == TrialOutcome::kSuccess && e.done && e.resting && e.upright &&
         e.set_down;
}

}  // namespace rg
