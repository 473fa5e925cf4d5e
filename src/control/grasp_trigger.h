#pragma once
// Grasp triggering (eq. 6): conditions on the palm and forward proximity and the fingertip angles
// that start a grasp attempt before the hand reaches its target.
//
// The paper lists the conditions but not how they combine; we trigger on
//   beta_near  or  (beta_far and beta_tips)  or  beta_occlude,
// i.e. the object is close to the palm, or it is between the fingers and they have wrapped
// around it, or a finger is blocked (re-grasping then sorts it out). Reaching the target
// untriggered is the fallback trigger (handled by the state machine).

#include <array>

#include "control/reflex_params.h"
#include "core/sensor_frame.h"

namespace rg {

enum class TriggerCause { kNone, kNear, kTips, kOcclude, kTarget };
const char* to_string(TriggerCause cause);

struct TriggerConditions {
  bool near = false, far = false, tips = false, occlude = false;
};

// q_tip: fingertip angles [rad] of (left, right), as finger_kinematics.h's fingertip_angle.
TriggerConditions trigger_conditions(const SensorFrame& sensors, const std::array<double, 2>& q_tip,
                                     const ReflexParams& p);
TriggerCause trigger_cause(const TriggerConditions& c);

}  // namespace rg
