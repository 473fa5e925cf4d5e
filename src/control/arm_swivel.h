#pragma once
// The arm's seventh degree of freedom, used: the elbow's swivel about the shoulder-wrist line.
//
// The paper solves the horizontal-gripper IK analytically; its arm is redundant so that the
// swivel can keep the joints inside their limits over the shelf and the bin. The rule:
//   - the zero swivel of the analytic solver (q3 = 0, the elbow up) whenever every joint is at
//     least `margin` inside its limits there (the grid study never leaves it);
//   - never more than `max_abs` from it (the elbow never below the horizontal);
//   - otherwise the swivel nearest the last one with that margin (a search over a grid);
//   - the swivel moves towards that choice at most `rate_max` per second, so q3 is smooth;
//   - when the rate-limited swivel is out of the limits the choice is taken at once (a jump,
//     counted); when no swivel reaches the pose with zero margin the pose is unreachable.
// Pure and allocation-free; the same selector runs in the tracker and in the planner's check of
// a whole trajectory (arm_reach.h), so what was checked is what is tracked.

#include "control/arm_ik.h"

namespace rg {

struct SwivelPolicy {
  // [rad] kept from every joint limit when a swivel allows it: the swivel starts turning
  // before a limit is met, so it can turn within its rate
  double margin = 0.15;
  double rate_max = 0.5;      // [rad/s] swivel speed towards the choice (the arm lags a faster one)
  double search_step = 0.05;  // [rad] grid of the search over [-max_abs, max_abs]
  // [rad] the elbow stays at or above the horizontal through the shoulder-wrist line: below it
  // (|swivel| -> pi) it swings into the shelf, the bin and the pedestal; the planner's checks
  // know no collisions, so those swivels are out of reach. Below pi/2, so the rate-limited
  // approach never wraps through pi.
  double max_abs = 1.5;
};

class SwivelSelector {
 public:
  explicit SwivelSelector(const SwivelPolicy& policy = {}) : policy_(policy) {}

  // IK of the horizontal palm pose at yaw [rad]; dt [s] since the last call (0 on the first:
  // the swivel of reset() is kept when it reaches the pose).
  // The result's success is false when no swivel reaches the pose within the limits.
  ArmIkResult solve(const ArmGeometry& arm, const Eigen::Vector3d& palm, double yaw, double dt);

  void reset(double swivel = 0.0) {
    swivel_ = swivel;
    jumps_ = 0;
  }
  double swivel() const { return swivel_; }  // [rad] of the last solution
  int jumps() const { return jumps_; }       // swivel steps above the rate limit since reset
  const SwivelPolicy& policy() const { return policy_; }

 private:
  SwivelPolicy policy_;
  double swivel_ = 0.0;
  int jumps_ = 0;
};

// the swivel [rad] of configuration q: the angle about S->W from the zero-swivel elbow to q's
// (exactly 0 within 1e-9 rad, so a zero-swivel arm stays on the analytic rule).
double arm_swivel(const ArmGeometry& arm, const ArmVector& q);

// smallest distance [rad] of q from a joint limit (negative: outside).
double joint_limit_margin(const ArmGeometry& arm, const ArmVector& q);

}  // namespace rg
