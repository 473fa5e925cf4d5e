#pragma once
// When a grasp trial may stop early: as soon as its outcome (trial_record.h) can no longer
// change. Pure, so the rule is tested on hand-made inputs and written once (docs/speed.md, "When a
// trial stops").

namespace rg {

enum class TrialStop {
  kRunning,
  // tilted over before any lift: nothing brings it back (knocked_over)
  kFellBeforeLift,
  // the controller has finished, no robot geom touches the object and it has rested for
  // kRestWindow: nothing acts on it but the support, so its end pose is this one
  kSettled,
  // the controller finished kSettleTime ago (the object never came to rest sooner)
  kSettleTimeout,
  // task.time_limit reached (the trial loop's own limit, not decide_trial_stop's)
  kTimeLimit,
};
const char* to_string(TrialStop stop);

// What the trial loop knows after each read (a controller tick); ground truth the controller
// never sees. A carried object that leaves the hand before the release is decided too (dropped),
// but the trial runs on so that its end pose says where it landed.
struct TrialProgress {
  double time = 0.0;           // [s]
  bool lifted = false;         // the object was ever kLiftedHeight above its start
  bool tilted_over = false;    // the object is more than kFallenTilt from upright now
  double finished_at = -1.0;   // [s] when the controller reached kDone or kFailed, -1 before
  bool robot_touches = false;  // any robot geom in contact with the object now
  double rest_since = -1.0;    // [s] since when the object is at rest (kRestSpeed), -1 moving
};

inline constexpr double kSettleTime = 0.5;  // [s] simulated at most after the controller ends
inline constexpr double kRestWindow = 0.1;  // [s] longer than a rocking cup's slow turn
inline constexpr double kRestSpeed = 1e-3;  // [m/s] of any point of the object (linear)
inline constexpr double kRestSpin = 0.02;   // [rad/s]

TrialStop decide_trial_stop(const TrialProgress& p);

}  // namespace rg
