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

  const ReflexConfig& r = s.reflex;
  c.reflex = {r.d_out_thresh,
              r.d_fwd_thresh,
              r.d_in_thresh,
              r.d_in_des,
              r.k_out,
              r.k_fwd,
              r.k_in,
              r.d_near,
              r.d_far,
              r.d_occlude,
              r.theta_close_deg * kDeg,
              r.gamma_a_deg * kDeg,
              r.r_power,
              r.gamma_v,
              r.gamma_f,
              r.t_fail};
  c.compliance = {r.field_kp_scale, r.tip_damping};

  const GraspConfig& g = s.grasp;
  c.grasp.squeeze_force = g.squeeze_force;
  c.grasp.hold_stiffness = g.hold_stiffness;
  c.grasp.min_close_time = g.min_close_time;
  c.grasp.baseline_close_time = g.baseline_close_time;
  c.grasp.max_regrasps = g.max_regrasps;
  c.grasp.regrasp_move_time = g.regrasp_move_time;
  c.regrasp_geometry.tip_radius = PlatformGeometry{}.finger.tip_radius;
  c.regrasp_geometry.clearance = g.regrasp_clearance;
  c.regrasp_geometry.pull_depth = g.pull_depth;
  c.regrasp_geometry.power_wrap = g.power_wrap_deg * kDeg;

  const TaskConfig& t = s.task;
  c.task.grasp_depth = t.grasp_depth;
  c.task.approach_distance = t.approach_distance;
  c.task.approach_speed = t.approach_speed;
  c.task.transport = {t.speed, t.acceleration, 2.0, 8.0, 0.2};
  c.task.lift_height = t.lift_height;
  c.task.transport_blend = t.transport_blend;
  c.task.release_time = t.release_time;
  c.task.retract_distance = t.retract_distance;

  c.arm = {s.arm.kp, s.arm.kd, s.arm.gravity_compensation};
  c.finger = {s.finger.kp_abd, s.finger.kp_flex, s.finger.kd};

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
