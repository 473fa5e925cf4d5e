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
    case RegraspKind::kNone:
      break;
  }
  return "none";
}

RegraspKind classify_regrasp(const ObjectEstimate& o, const std::array<double, 2>& tip_x,
                             const ReflexParams& p) {
  if (!o.valid) return RegraspKind::kNone;
  const double x = o.centre.x();
  if (x > tip_x[0] && x > tip_x[1]) return RegraspKind::kPull;                           // (7)
  if (x < tip_x[0] && x < tip_x[1] && o.radius < p.r_power) return RegraspKind::kPinch;  // (8)
  return RegraspKind::kPower;                                                            // (9)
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
    case RegraspKind::kNone:
      break;
  }
  return plan;
}

}  // namespace rg
