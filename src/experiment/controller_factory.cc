#include "experiment/controller_factory.h"

#include <cmath>

#include "core/error.h"

namespace rg {

ControllerKind controller_kind(const std::string& name) {
  if (name == "baseline") return ControllerKind::kBaseline;
  if (name == "partial") return ControllerKind::kPartial;
  if (name == "full") return ControllerKind::kFull;
  throw ConfigError("controller '" + name + "': unknown (expected baseline|partial|full)");
}

GraspControllerConfig make_controller_config(const Scenario& s, ControllerKind kind) {
  GraspControllerConfig c;
  c.kind = kind;
  c.reflexes = reflexes_of(kind);
  c.control_period = 1.0 / s.rates.controller_hz;

  // the scenario holds the controller's own parameter structs (scenario.h); ArmConfig and
  // TaskConfig extend ArmGains and TaskMotion with what the trial around the controller needs,
  // which the copies leave behind
  c.reflex = s.reflex;
  c.compliance = s.compliance;
  c.grasp = s.grasp;
  c.regrasp_geometry = s.regrasp;
  c.regrasp_geometry.tip_radius = PlatformGeometry{}.finger.tip_radius;
  c.task = static_cast<const TaskMotion&>(s.task);
  c.arm = static_cast<const ArmGains&>(s.arm);
  c.finger = s.finger;

  // Fig. 3: (a) the baseline's gap is the object's width plus a clearance, (b) the reflex
  // controllers' wide pose
  const double tip_radius = PlatformGeometry{}.finger.tip_radius;
  const double gap = kind == ControllerKind::kBaseline
                         ? s.pose.baseline_object_width + s.pose.baseline_clearance
                         : s.pose.reflex_gap;
  // the fingertip's heading is the base-to-tip direction, so the finger is nearly straight
  const FingerGeometry finger;
  const double tip_y = 0.5 * gap + tip_radius;
  const double heading = std::atan2(finger.base_half_spacing - tip_y, s.pose.tip_x - finger.base_x);
  c.nominal_tip = {s.pose.tip_x, tip_y, heading};
  return c;
}

}  // namespace rg
