#pragma once
// The states of Fig. 4 and what a GraspController reports about itself (for logs, results and
// video overlays).

#include <array>

#include "control/grasp_trigger.h"
#include "control/regrasp_planner.h"

namespace rg {

enum class GraspPhase {
  kApproach,  // arm to the target, fingers in the open-hand pose with the fields active
  // contour following's aimed close: the open tips move to the line through the object's widest
  // point the proximity sensors see, then the closing starts (reflex controllers, palm trigger)
  kAim,
  kClosing,  // grasp attempt: force-controlled close, evaluated by eq. (10)
  kRegrasp,  // executing a re-grasp plan
  kLift,
  kTransport,
  kPlace,    // lowering to the place height
  kRelease,  // opening the hand
  kRetract,
  kDone,    // released at the place location
  kFailed,  // gave up (t_fail, empty hand, unreachable target); the hand opened and withdrew
};
const char* to_string(GraspPhase phase);

// How the arm went from its start pose to the approach's pre-grasp. Nothing but the approach
// itself may pass the plane of the pre-grasp's fingertips (the objects are beyond it) below the
// goal's transit_clear_z: over the objects when the goal gives that height, else a joint move
// that stays behind the plane, else a palm line, and when none is reachable the joint move runs
// and is counted (GraspStatus::plans_unreachable).
enum class TransitPath {
  kNone,           // no transit (the start was the pre-grasp, or no pre-grasp was reachable)
  kJoint,          // joint space, the hand behind the plane all the way
  kJointOver,      // joint space to above the pre-grasp, over the objects, then straight down
  kLine,           // a straight palm line (the joint move would have swept ahead)
  kJointSweeping,  // joint space, sweeping ahead of the plane: nothing else was reachable
};
const char* to_string(TransitPath path);

struct GraspStatus {
  GraspPhase phase = GraspPhase::kApproach;
  TriggerCause trigger = TriggerCause::kNone;
  double trigger_time = -1.0;  // [s] RobotState time of the trigger
  double grasp_time = -1.0;    // [s] when the grasp was declared (or the baseline lifted)
  int regrasps = 0;
  std::array<RegraspKind, 8> regrasp_kinds{};
  std::array<RegraspReason, 8> regrasp_reasons{};  // which branch of eqs. (7)-(9) chose each
  // finger IK targets outside the finger's reach or joint limits, replaced by the nearest
  // reachable tip position (finger_ik.h); counted, never clamped in silence
  int ik_unreachable = 0;
  // aimed closes (the reflex controllers' trigger with the palm ray within d_far) for which the
  // inward rays had seen no circle on the approach: the object was assumed on the palm's axis
  // with GraspParams::default_radius (counted: a fallback, never silent)
  int aim_assumed = 0;
  // aimed closes whose seen circle was corrected: its radius clamped to 1-8 cm, or the palm ray
  // passing beside it (the centre then taken at the palm ray's hit) (counted, never silent)
  int aim_circle_limited = 0;
  // arm: controller ticks whose palm pose no swivel reached (the last joint target was held),
  // and swivel steps above its rate limit (arm_swivel.h)
  int arm_ik_held = 0;
  int arm_swivel_jumps = 0;
  // the arm's plans (checked sample by sample before they run, arm_reach.h): the approach's
  // straight segment [m] after any shortening that made it reachable, and plans no change made
  // reachable (they run, and their held samples count in arm_ik_held)
  double approach_distance = 0.0;
  int plans_unreachable = 0;
  TransitPath transit = TransitPath::kNone;
  std::array<std::array<bool, 3>, 2> field_active{};  // per finger: out, forward, in
  bool failed_empty = false;                          // gave up because the hand closed on nothing
  bool finished() const { return phase == GraspPhase::kDone || phase == GraspPhase::kFailed; }
};

}  // namespace rg
