#pragma once
// The controller's last word on a command: q_des inside the platform's joint limits. The backends
// clamp too (sim: to the model's ranges, the same numbers; hardware: CommandLimiter), but a
// command that relies on that clamp is one the controller did not mean (the DIP heading hold and
// a re-grasp's curl ask for a little past the stops), and under sensor faults a target far
// outside the range is a symptom worth stopping at the source.

#include "control/platform_geometry.h"
#include "core/joint_command.h"

namespace rg {

void clamp_to_joint_limits(const PlatformGeometry& geometry, JointCommand& cmd);

}  // namespace rg
