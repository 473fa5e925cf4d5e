#pragma once
// Parameters of the reflexive grasping controller. Defaults are the paper's Table I; what the
// paper leaves open is documented here. Scenario embeds these structs and registers their
// fields as keys (scenario_schema.cc, `reflexgrasp keys`): one set of defaults for every run.
// SI units: m, s, N, rad.

#include <numbers>

namespace rg {

inline constexpr double kDeg = std::numbers::pi / 180.0;

// Table I, and the thresholds of eqs. (3)-(10).
struct ReflexParams {
  // potential field distances (eq. 3-5): activation thresholds and the inward nominal distance
  double d_out_thresh = 0.09;
  double d_fwd_thresh = 0.09;
  double d_in_thresh = 0.09;
  double d_in_des = 0.06;
  // potential field stiffnesses [N/m]
  double k_out = 20.0;
  double k_fwd = 30.0;
  double k_in = 12.0;
  // grasp triggering (eq. 6)
  double d_near = 0.05;
  double d_far = 0.09;
  double d_occlude = 0.04;
  // fingertip angle below which a finger counts as wrapped (eq. 6); the paper leaves it open.
  // Our q_tip is pi/2 for a straight finger, smaller as it wraps inward (finger_kinematics.h).
  double theta_close = 80.0 * kDeg;
  // re-grasping (eqs. 7-9)
  double gamma_a = 20.0 * kDeg;  // antipodal angle threshold
  double r_power = 0.03;         // radius below which a wrapped object is pinched
  // grasp success (eq. 10) and termination
  double gamma_v = 0.2;  // [m/s] fingertip speed
  double gamma_f = 0.5;  // [N] normal force
  double t_fail = 3.0;   // [s] from the trigger to giving up
};

// How a potential field becomes finger motion (after the group's public gripper demos,
// saloutos/brl_gripper): while a field acts on a finger, its flexion stiffness is scaled down,
// the tip is damped in Cartesian space, the field force enters MCP and PIP as J^T F, and DIP
// holds the fingertip's heading.
struct FieldCompliance {
  double kp_scale = 0.05;    // flexion kp multiplier while the finger's field is active
  double tip_damping = 1.0;  // [N s/m] Cartesian damping at the fingertip
};

}  // namespace rg
