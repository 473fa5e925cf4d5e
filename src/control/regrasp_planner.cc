#include "control/regrasp_planner.h"

#include <cmath>

namespace rg {

const char* to_string(RegraspKind kind) {
  switch (kind) {
    case RegraspKind::kPull: return "pull";
    case RegraspKind::kPinch: return "pinch";
    case RegraspKind::kPower: return "power";
    case RegraspKind::kNone: break;
  }
  return "none";
}

RegraspKind classify_regrasp(const ObjectEstimate& o, const std::array<double, 2>& tip_x,
                             const ReflexParams& p) {
  if (!o.valid) return RegraspKind::kNone;
  const double x = o.centre.x();
  if (x > tip_x[0] && x > tip_x[1]) return RegraspKind::kPull;                         // (7)
  if (x < tip_x[0] && x < tip_x[1] && o.radius < p.r_power) return RegraspKind::kPinch;  // (8)
  return RegraspKind::kPower;                                                          // (9)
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
  plan.kind = classify_regrasp(o, {tip[0].x(), tip[1].x()}, p);
  if (plan.kind == RegraspKind::kNone) return plan;
  const Eigen::Vector3d& c = o.centre;
  switch (plan.kind) {
    case RegraspKind::kPull: {
      // keep the pinch and draw both tips back by the distance the centre must travel
      const double back = std::max(0.0, c.x() - g.pull_depth);
      for (int f = 0; f < 2; ++f) plan.target[0][f] = {tip[f].x() - back, tip[f].y(), 0.0};
      plan.squeeze_during_first = true;
      const Eigen::Vector3d pulled(c.x() - back, c.y(), c.z());
      plan.target[1] = pinch_targets(pulled, o.radius, g);
      plan.waypoints = 2;
      plan.squeeze_centre = pulled;
      break;
    }
    case RegraspKind::kPinch:
      plan.target[0] = pinch_targets(c, o.radius, g);
      plan.waypoints = 1;
      plan.squeeze_centre = c;
      break;
    case RegraspKind::kPower: {
      // open around the object first, then curl the tips past its widest point
      plan.target[0] = pinch_targets(c, o.radius, g);
      const double a = g.power_wrap;
      const double reach = o.radius + g.tip_radius;
      plan.target[1] = {TipTarget{c.x() + reach * std::sin(a), c.y() + reach * std::cos(a), a},
                        TipTarget{c.x() + reach * std::sin(a), c.y() - reach * std::cos(a), a}};
      plan.waypoints = 2;
      plan.squeeze_centre = c;
      break;
    }
    case RegraspKind::kNone: break;
  }
  return plan;
}

}  // namespace rg
