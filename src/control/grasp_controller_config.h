#pragma once
// Everything that configures a GraspController. The three controllers of Sec. V-A share it and
// differ only in `reflexes` and the nominal hand pose (make_controller_config in
// src/experiment builds them from the scenario; nominal_tip in home_pose.h the pose).

#include <string>

#include "control/arm_reach.h"
#include "control/arm_tracker.h"
#include "control/cartesian_trajectory.h"
#include "control/reflex_params.h"
#include "control/regrasp_planner.h"

namespace rg {

// The rows of control/controller_table.h, which also implements these three.
enum class ControllerKind { kBaseline, kPartial, kFull };
const char* to_string(ControllerKind kind);
// The kind named `name` (a row of the table); throws ConfigError for an unknown name.
ControllerKind controller_kind(const std::string& name);

struct ReflexSwitches {
  bool collision_avoidance = false;  // out and forward potential fields
  bool contour_following = false;    // inward potential field
  bool triggering = false;           // early grasp triggers (eq. 6)
  bool evaluation = false;           // grasp evaluation (eq. 10) and t_fail
  bool regrasp = false;              // re-grasp planning (eqs. 7-9)
};

struct FingerGains {
  double kp_abd = 8.0;   // [N m/rad]
  double kp_flex = 2.5;  // [N m/rad]
  double kd = 0.05;      // [N m s/rad]
};

// Motion of the task around the grasp (not in the paper's Table I; scenario keys task.*).
struct TaskMotion {
  // [m] palm (abduction axes) -> object centre at the target, along the approach: the palm ToF
  // offset (21 mm) + d_near (50 mm) + the cup's radius (32.5 mm), so that the hand arrives at the
  // nominal location as beta_near would stop it there (docs/grid-study.md, "What was changed in the
  // simulated platform")
  double grasp_depth = 0.1035;
  double approach_distance = 0.20;  // [m] the approach's straight final segment
  double approach_speed = 0.25;     // [m/s] peak speed on it
  // [m/s^2] peak acceleration on it, apart from the transport's: at 2 a 0.25 m minimum-jerk
  // approach peaks at 0.55 m/s whatever approach_speed asks (the bandwidth study's speed axis)
  double approach_acceleration = 2.0;
  CartesianLimits transport{0.5, 2.0, 2.0, 8.0, 0.2};  // everything else
  double lift_height = 0.10;                           // [m]
  // the carry's via points (lifted, above the place) are passed without stopping: each move
  // starts this fraction of the shorter of it and the previous move before that one ends
  double transport_blend = 0.0;
  double place_clearance = 0.005;  // [m] palm height above the grasp height when releasing
  double release_time = 0.4;       // [s] fingers opening before the hand withdraws
  double retract_distance = 0.08;  // [m] back along -approach after release
};

struct GraspParams {
  // [N] per fingertip: holds the heaviest object of the shelf (a full can, 0.35 kg, mu 0.6 against
  // the tips) at the transport's 2 m/s^2 with a safety factor of 2, m (g + a) S / (2 mu) = 6.9 N
  double squeeze_force = 7.0;
  double hold_stiffness = 200.0;  // [N/m] holds the tip on its closing line
  double hold_damping = 2.0;      // [N s/m]
  double min_close_time = 0.25;   // [s] closing before a re-grasp may be planned
  double settle_time = 0.15;      // [s] the tips stopped this long: the attempt has ended
  // [m/s] a tip this slow has stopped: a tenth of gamma_v, 3 mm over settle_time, about eight
  // XM430 velocity counts (0.024 rad/s) at the finger's 0.1 m lever. gamma_v itself is met by a
  // tip still closing on the object (0.2 m/s is 3 cm over settle_time)
  double stopped_speed = 0.02;
  double baseline_close_time = 0.8;  // [s] the baseline's closing time before it lifts
  // [rad] the baseline's closing, added to MCP, PIP and DIP: at kp_flex (2.5 N m/rad) a stalled
  // joint squeezes with at most 1.5 N m, about a third of the XM430's stall torque
  double flex_close = 0.6;
  double flex_close_time = 0.4;  // [s] over which the closing flexion is commanded
  int max_regrasps = 3;
  // beyond the paper: after a close triggered by a blocked finger (beta_occlude) with nothing in
  // the palm ray's view, the re-opened hand steps sideways to where that finger's forward ray saw
  // the object before it goes on (RegraspKind::kReaim). Off: it goes on straight, as the paper's
  // re-grasps are finger motions with the arm at the commanded grasp location
  bool reaim_blocked = false;
  double regrasp_move_time = 0.35;  // [s] per re-grasp waypoint
  double empty_q_tip = 0.35;        // [rad] tips this far closed with no contact: empty hand
  double default_radius = 0.03;     // [m] object radius assumed when the inward rays see nothing
};

// The two nominal hand poses of Fig. 3 (scenario keys pose.*): the baseline's gap is the
// object's width plus a clearance; the reflex controllers open wider, their fingertips where the
// group's public potential-field demo opens them (saloutos/brl_gripper,
// finger_demos/potential_fields.py: MCR, MCP, PIP, DIP = 0, 0.4, -1.1, 1.2 rad in hand.xml's
// convention puts the tip centres 123.7 mm ahead of the finger bases at +-65.8 mm, a 111.6 mm
// surface gap). The demo also turns its distal links 0.5 rad outward; the wide pose keeps them
// on the base-to-tip line instead (docs/grid-study.md, "What was changed": turned outward, the
// forward rays splay 29 deg and beta_occlude fires on cups beside the hand). nominal_tip()
// (home_pose.h) makes GraspControllerConfig::nominal_tip of them.
struct NominalPoses {
  double baseline_object_width = 0.065;  // [m] the width the planner hands the baseline
  double baseline_clearance = 0.010;     // [m] added to it
  double reflex_gap = 0.1116;            // [m] fingertip surface gap of the wide pose (the demo's)
  // [rad] the wide pose's distal heading (positive towards the other finger): the base-to-tip
  // direction of the demo's tip, atan2(56.5 - 65.8, 123.7) mm; the demo's own is -0.5
  double reflex_heading = -0.075;
  double tip_x = 0.1237;  // [m] fingertip centres ahead of the palm (the demo's)
};

struct GraspControllerConfig {
  ControllerKind kind = ControllerKind::kFull;
  ReflexSwitches reflexes;
  ReflexParams reflex;
  FieldCompliance compliance;
  RegraspGeometry regrasp_geometry;
  GraspParams grasp;
  TaskMotion task;
  ArmGains arm;
  FingerGains finger;
  TipTarget nominal_tip{0.13, 0.08, 0.0};  // left tip; the right one is mirrored in y
  // the left tip at the place: every controller opens to the wide pose there, clear of the object
  // it set down, before the hand retracts (the baseline's own pose leaves 5 mm beside a cup)
  TipTarget release_tip{0.1237, 0.0658, -0.075};
  double control_period = 1.0 / 300.0;  // [s] between update() calls: plans are checked at it
  SwivelPolicy swivel;                  // the arm's redundancy (arm_swivel.h)
  // planned paths are slowed until every joint stays under this fraction of its speed limit
  // (arm_reach.h fit_joint_speeds): a transit past the shoulder axis otherwise asks q1 for more
  // than the PD tracks, the palm sags and lags (measured: 9 mm low, j1 2 rad behind)
  double arm_speed_fraction = 0.3;
};

// The table's switches for `kind`.
ReflexSwitches reflexes_of(ControllerKind kind);

}  // namespace rg
