#pragma once
// A clutter attempt's outcome from what was seen of it: a pure rule, tested on hand-made
// evidence (as classify_trial, trial_classification.h, is the grid trial's).

namespace rg {

enum class ClutterOutcome {
  kSuccess,        // the targeted object ended in the bin
  kDropped,        // grasped, but not in the bin at the end
  kMissed,         // the controller gave up without lifting it
  kFalsePositive,  // the target was a detection of nothing
  kTimeout,        // task.time_limit ran out
  kSimFault,       // MuJoCo warned: the scene ends there
};
const char* to_string(ClutterOutcome outcome);

// What the episode saw of an attempt (simulation ground truth and the controller's status at
// the end, after the arm's return to the camera-clear pose).
struct ClutterEvidence {
  bool sim_fault = false;       // MuJoCo warned, or the loop or the return stopped on a fault
  bool false_positive = false;  // the detection was of no object of the pool
  bool in_bin = false;          // the targeted object is in the bin
  bool grasped = false;         // the controller declared a grasp
  bool finished = false;        // the controller finished (done or gave up)
};

// The first rule that holds decides, in this order: fault, false positive, success (in the bin:
// the bin is the place here, not the grid trial's set-down rule, task.set_down_tolerance),
// dropped (grasped, not in the bin), timeout (not finished), then missed.
ClutterOutcome classify_attempt(const ClutterEvidence& e);

}  // namespace rg
