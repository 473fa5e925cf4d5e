#pragma once
// One finished trial of a study: a row of trials.csv. Offsets in millimetres (docs/design.md,
// "Frames"), times in simulated seconds.

#include <array>
#include <limits>
#include <string>

#include "wire/wire_clamps.h"

namespace rg {

// A quantity a trial did not measure (no lift, no release): NaN, an empty field in trials.csv.
inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

enum class TrialOutcome {
  kSuccess,
  kMissed,       // never held the object (it stayed on the table, standing)
  kKnockedOver,  // the object fell over before it was lifted
  kDropped,      // lifted (or held), then lost, or not set down standing where it was released
  kTimeout,      // the controller did not finish within the trial's time limit
  kSimFault,     // MuJoCo raised a warning (the trial's physics is not trustworthy)
  // not a trial: the object stood inside the open hand, or in the way it came in, at the start
  // (trial/start_clearance.h); not run, and in no area
  kInsideHand,
};

const char* to_string(TrialOutcome outcome);
// Throws ConfigError for an unknown name (a corrupt trials.csv).
TrialOutcome outcome_from_string(const std::string& name);

struct TrialRecord {
  std::string controller;  // baseline | partial | full
  int cell = 0;            // index in the study's cell order (row-major over the grid)
  int ix = 0, iy = 0;      // grid indices; offset = index * step
  double dx_mm = 0.0;      // object offset from the nominal grasp location, world x [mm]
  double dy_mm = 0.0;      // world y [mm]
  bool success = false;
  TrialOutcome outcome = TrialOutcome::kMissed;
  double time_to_grasp = -1.0;  // [s] from start to a declared grasp (-1: none)
  double trial_time = 0.0;      // [s] simulated until the trial ended
  int regrasps = 0;
  std::string regrasp_kinds;  // e.g. "pull+pinch" ('+'-separated, empty when none)
  double peak_force = 0.0;    // [N] largest fingertip contact force
  std::string trigger;        // what started the grasp (near, tips, occlude, target, none)
  std::string fault;          // the MuJoCo warning for sim faults
  // safety under faults (simulation ground truth): the largest force one finger or the palm
  // exerted on the object [N], and the controller ticks whose command broke a limit
  // (trial/command_check.h)
  double peak_grip_force = 0.0;
  int command_violations = 0;
  // Where the object was and went (simulation ground truth, world frame [mm], angles [deg]):
  // its centre at the start and after the settle time, its tilt from upright and its yaw about
  // world z at the end, and the end's xy distance from task.place_xy (recorded, not a gate).
  double obj_start_x_mm = 0.0, obj_start_y_mm = 0.0;
  double obj_end_x_mm = 0.0, obj_end_y_mm = 0.0, obj_end_z_mm = 0.0;
  double obj_end_tilt_deg = 0.0, obj_end_yaw_deg = 0.0;
  double place_error_mm = 0.0;
  // The object's centre in the gripper frame (site "palm": x forward, y towards the left finger,
  // z up) when the lift began [mm]; NaN when there was no lift.
  double grasp_dx_mm = kNotMeasured, grasp_dy_mm = kNotMeasured, grasp_dz_mm = kNotMeasured;
  double first_contact_time = -1.0;  // [s] first finger-object contact (-1: none)
  int ik_unreachable = 0;            // finger IK targets replaced by the nearest reachable one
  int aim_assumed = 0;  // aimed closes with no circle seen: object assumed on the palm's axis
  int aim_circle_limited = 0;  // aimed closes whose seen circle was clamped or beside the palm ray
  // the arm: controller ticks that held the last joint target (no swivel reached the palm pose),
  // swivel steps above its rate limit, and planned paths not all reachable (arm_reach.h)
  int arm_ik_held = 0;
  int arm_swivel_jumps = 0;
  int arm_plans_unreachable = 0;
  std::string regrasp_reasons;  // e.g. "beyond_tips+straddle", one per re-grasp
  // The release (the success rule's "set down"): finger-object contacts when the controller
  // entered kRelease (-1: it never did), and the xy distance [mm] the object moved from there to
  // its end position (NaN without a release).
  int release_contacts = -1;
  double set_down_mm = kNotMeasured;
  // sim.wire_codecs: command fields the wire's encoders saturated over the trial (one per field
  // per controller tick), indexed by hw::ClampKind; all zero with the codecs off.
  std::array<int, hw::kClampKinds> wire_clamps{};
  // why the trial ended when it did (trial/trial_stop.h): its outcome could no longer
  // change, or the time limit
  std::string stop;
  // after a success: 1 when the object was also set down at the place, resting and standing within
  // task.upright_tolerance_deg, no further than task.set_down_tolerance from where the release
  // began (not dropped from height, not dragged by the retracting hand); 0 otherwise
  int set_down = 0;
};

}  // namespace rg
