#pragma once
// Grasp evaluation (eq. 10): both fingertips have stopped, both press with a normal force above
// gamma_F, and the palm sees the object (beta_far).

#include <array>

#include "control/reflex_params.h"
#include "core/sensor_frame.h"

namespace rg {

struct GraspEvaluation {
  bool tips_still = false;   // v_tip < gamma_v for both
  bool forces_ok = false;    // |F_z| > gamma_F for both
  bool object_seen = false;  // beta_far
  bool success() const { return tips_still && forces_ok && object_seen; }
};

// tip_speed: |v_tip| [m/s] of (left, right) in the gripper frame.
GraspEvaluation evaluate_grasp(const SensorFrame& sensors, const std::array<double, 2>& tip_speed,
                               const ReflexParams& p);

}  // namespace rg
