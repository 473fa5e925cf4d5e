#pragma once
// Re-grasp decisions (Sec. IV-C, eqs. 7-9), from the object's circle estimate and the fingertip
// positions in the gripper frame (x forward from the palm):
//   (7) object beyond both tips  -> pull: pinch it, draw it towards the palm, then re-pinch
//   (8) object behind both tips, r_obj <  r_power -> pinch: tips back to an antipodal pinch
//   (9) behind both and r_obj >= r_power, or the tips straddle x_obj -> power: wrap around it
// A plan is a short list of fingertip waypoints (position and heading per finger) followed by a
// squeeze towards the estimated centre. Every plan first opens the tips sideways clear of the
// object, so the fingers never drag it while they reposition.

#include <Eigen/Core>
#include <array>

#include "control/object_estimate.h"
#include "control/reflex_params.h"

namespace rg {

// kReopen: an early-triggered close found nothing between the tips (an occluded finger, eq. 6):
// the hand opens again and the approach goes on (the paper: the controller "can rely on the
// re-grasping if a finger is blocked"). kReaim: the same, but the close was triggered by a blocked
// finger while the palm ray saw nothing: the object is where that finger's forward ray saw it,
// so the open hand first steps sideways to put it between the tips.
enum class RegraspKind { kNone, kPull, kPinch, kPower, kReopen, kReaim };
const char* to_string(RegraspKind kind);

// Which branch of eqs. (7)-(9) chose the plan (trials.csv `regrasp_reasons`).
enum class RegraspReason {
  kNone,
  kBeyondTips,    // (7) x_obj beyond both tips
  kBehindSmall,   // (8) behind both tips, r_obj < r_power
  kBehindLarge,   // (9) behind both tips, r_obj >= r_power
  kStraddle,      // (9) the tips straddle x_obj
  kEmptyEarly,    // the close an early trigger started ended empty before the target (kReopen)
  kBlockedEarly,  // that close stopped on contacts that place no object (a neighbour; kReopen)
  // the tips touch nothing but the palm ray sees the object within d_far, behind them (the tips
  // closed in front of it): planned from the palm ray's circle, as (8) and (9) would be
  kUntouchedSmall,  // (8): kPinch
  kUntouchedLarge,  // (9): kPower
};
const char* to_string(RegraspReason reason);

struct TipTarget {
  double x = 0, y = 0;  // fingertip centre [m], gripper frame
  double heading = 0;   // [rad], positive towards the other finger (finger_ik.h)
};

struct RegraspPlan {
  static constexpr int kMaxWaypoints = 3;
  RegraspKind kind = RegraspKind::kNone;
  RegraspReason reason = RegraspReason::kNone;
  int waypoints = 0;
  std::array<std::array<TipTarget, 2>, kMaxWaypoints> target{};  // [waypoint][finger]
  // the waypoint (or -1) that is a squeeze whose hold line slides to the target: the pull
  int squeeze_waypoint = -1;
  Eigen::Vector3d squeeze_centre = Eigen::Vector3d::Zero();  // where the squeeze points
};

struct RegraspGeometry {
  double tip_radius = 0.010;
  double clearance = 0.008;         // [m] gap left between tip and object before re-squeezing
  double pull_depth = 0.08;         // [m] object centre x (gripper) to pull a far object back to
  double power_wrap = 50.0 * kDeg;  // angle past the object's widest point the tips wrap to
};

RegraspReason classify_regrasp_reason(const ObjectEstimate& object,
                                      const std::array<double, 2>& tip_x, const ReflexParams& p);
RegraspKind regrasp_kind_of(RegraspReason reason);
RegraspKind classify_regrasp(const ObjectEstimate& object, const std::array<double, 2>& tip_x,
                             const ReflexParams& p);
RegraspPlan plan_regrasp(const ObjectEstimate& object,
                         const std::array<Eigen::Vector3d, 2>& tip_position, const ReflexParams& p,
                         const RegraspGeometry& g);

}  // namespace rg
