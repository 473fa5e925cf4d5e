#include "trial/controller_factory.h"

#include "control/home_pose.h"

namespace rg {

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
  // controllers' wide pose (control/home_pose.h, so the emulator starts in the same pose)
  c.nominal_tip = nominal_tip(PlatformGeometry{}.finger, s.pose, kind);
  c.release_tip = nominal_tip(PlatformGeometry{}.finger, s.pose, ControllerKind::kFull);
  return c;
}

}  // namespace rg
