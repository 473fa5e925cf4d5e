#pragma once
// A trial's outcome from what was seen of it: a pure rule, tested on hand-made evidence.

#include "trial/trial_record.h"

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
  bool released = false;            // the controller reached the place and began the release
};

// The paper's success (Sec. V-A): "the gripper must grasp the object and then transport it to a
// predetermined place position", judged there, before the release: carried (lifted) and still in
// the hand when the release began at the place. How it was then set down is its own judgement
// (set_down_after). The first rule that holds decides, in this order: fault, knocked over before
// a lift, success, dropped (carried or held, then lost before the place), timeout, then missed
// (standing) or knocked over.
TrialOutcome classify_trial(const TrialEvidence& e);

// After a success: set down at the place, resting, standing, and no further than
// set_down_tolerance from where the release began.
bool set_down_after(const TrialEvidence& e);

}  // namespace rg
