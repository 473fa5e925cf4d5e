#include "control/regrasp_planner.h"

#include <cmath>

namespace rg {

const char* to_string(RegraspKind kind) {
  switch (kind) {
    case RegraspKind::kPull:
      return "pull";
    case RegraspKind::kPinch:
      return "pinch";
    case RegraspKind::kPower:
      return "power";
    case RegraspKind::kReopen:
      return "reopen";
    case RegraspKind::kReaim:
      return "reaim";
    case RegraspKind::kNone:
      break;
  }
  return "none";
}

const char* to_string(RegraspReason reason) {
  switch (reason) {
    case RegraspReason::kBeyondTips:
      return "beyond_tips";
    case RegraspReason::kBehindSmall:
      return "behind_small";
    case RegraspReason::kBehindLarge:
      return "behind_large";
    case RegraspReason::kStraddle:
      return "straddle";
    case RegraspReason::kEmptyEarly:
      return "empty_early";
    case RegraspReason::kBlockedEarly:
      return "blocked_early";
    case RegraspReason::kUntouchedSmall:
      return "untouched_small";
    case RegraspReason::kUntouchedLarge:
      return "untouched_large";
    case RegraspReason::kNone:
      break;
  }
  return "none";
}

RegraspReason classify_regrasp_reason(const ObjectEstimate& o, const std::array<double, 2>& tip_x,
                                      const ReflexParams& p) {
  if (!o.valid) return RegraspReason::kNone;
  const double x = o.centre.x();
  if (x > tip_x[0] && x > tip_x[1]) return RegraspReason::kBeyondTips;  // (7)
  if (x < tip_x[0] && x < tip_x[1]) {
    return o.radius < p.r_power ? RegraspReason::kBehindSmall   // (8)
                                : RegraspReason::kBehindLarge;  // (9)
  }
  return RegraspReason::kStraddle;  // (9)
}

RegraspKind regrasp_kind_of(RegraspReason reason) {
  switch (reason) {
    case RegraspReason::kBeyondTips:
      return RegraspKind::kPull;
    case RegraspReason::kBehindSmall:
    case RegraspReason::kUntouchedSmall:
      return RegraspKind::kPinch;
    case RegraspReason::kBehindLarge:
    case RegraspReason::kUntouchedLarge:
    case RegraspReason::kStraddle:
      return RegraspKind::kPower;
    case RegraspReason::kEmptyEarly:
    case RegraspReason::kBlockedEarly:
      return RegraspKind::kReopen;
    case RegraspReason::kNone:
      break;
  }
  return RegraspKind::kNone;
}

RegraspKind classify_regrasp(const ObjectEstimate& o, const std::array<double, 2>& tip_x,
                             const ReflexParams& p) {
  return regrasp_kind_of(classify_regrasp_reason(o, tip_x, p));
}

namespace {

// Antipodal pinch across the object's widest line: tips at y = +-(r + tip radius + clearance),
// pointing straight ahead so the squeeze meets the surface along its normal.
std::array<TipTarget, 2> pinch_targets(const Eigen::Vector3d& c, double r,
                                       const RegraspGeometry& g) {
  const double half = r + g.tip_radius + g.clearance;
  return {TipTarget{c.x(), c.y() + half, 0.0}, TipTarget{c.x(), c.y() - half, 0.0}};
}

}  // namespace

RegraspPlan plan_regrasp(const ObjectEstimate& o, const std::array<Eigen::Vector3d, 2>& tip,
                         const ReflexParams& p, const RegraspGeometry& g) {
  RegraspPlan plan;
  plan.reason = classify_regrasp_reason(o, {tip[0].x(), tip[1].x()}, p);
  plan.kind = regrasp_kind_of(plan.reason);
  if (plan.kind == RegraspKind::kNone) return plan;
  const Eigen::Vector3d& c = o.centre;
  // open sideways where the tips are, wide of the object
  const double wide = o.radius + g.tip_radius + 3.0 * g.clearance;
  plan.target[0] = {TipTarget{tip[0].x(), c.y() + wide, 0.0},
                    TipTarget{tip[1].x(), c.y() - wide, 0.0}};
  plan.squeeze_centre = c;
  switch (plan.kind) {
    case RegraspKind::kPull: {
      // reach around the object, pinch it and draw it towards the palm while squeezing
      plan.target[1] = pinch_targets(c, o.radius, g);
      const double back = std::max(0.0, c.x() - g.pull_depth);
      plan.target[2] = plan.target[1];
      for (auto& t : plan.target[2]) t.x -= back;
      plan.squeeze_waypoint = 2;
      plan.waypoints = 3;
      plan.squeeze_centre = Eigen::Vector3d(c.x() - back, c.y(), c.z());
      break;
    }
    case RegraspKind::kPinch:
      // back to an antipodal pinch across the object's widest line
      plan.target[1] = pinch_targets(c, o.radius, g);
      plan.waypoints = 2;
      break;
    case RegraspKind::kPower: {
      // curl the tips past the object's widest point and squeeze towards its centre
      const double a = g.power_wrap;
      const double reach = o.radius + g.tip_radius;
      plan.target[1] = {TipTarget{c.x() + reach * std::sin(a), c.y() + reach * std::cos(a), a},
                        TipTarget{c.x() + reach * std::sin(a), c.y() - reach * std::cos(a), a}};
      plan.waypoints = 2;
      break;
    }
    case RegraspKind::kReopen:  // not planned from contacts: the controller opens and goes on
    case RegraspKind::kReaim:
    case RegraspKind::kNone:
      break;
  }
  return plan;
}

}  // namespace rg
