#pragma once
// A trial's outcome from what was seen of it: a pure rule, tested on hand-made evidence.

#include "experiment/trial_record.h"

namespace rg {

// What the trial saw (simulation ground truth and the controller's status at the end).
struct TrialEvidence {
  bool sim_fault = false;           // MuJoCo raised a warning
  bool fell_before_lift = false;    // tilted past the fallen angle before it was ever carried
  bool lifted = false;              // carried above its start
  bool done = false;                // the controller reached kDone
  bool finished = false;            // the controller finished (done or gave up)
  bool grasped = false;             // the controller declared a grasp
  bool in_hand_at_release = false;  // finger-object contacts when the release began
  bool resting = false;             // back at its start height at the end
  bool upright = false;             // within task.upright_tolerance_deg of upright at the end
  bool set_down = false;            // released, and no further than set_down_tolerance from there
};

// The paper's success: grasped, then transported to the place position. Here: carried (lifted),
// still in the hand when the release began, and set down there: resting, standing, and no
// further than set_down_tolerance from where the release began (not dropped from height, not
// knocked away by the retracting hand). The first rule that holds decides, in this order: fault,
// knocked over before a lift, success, dropped (carried or held, then lost), timeout, then missed
// (standing) or knocked over.
TrialOutcome classify_trial(const TrialEvidence& e);

}  // namespace rg
