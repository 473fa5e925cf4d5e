#pragma once
// The last check before a command reaches the wire: every field finite, and position, velocity,
// torque and gains clamped to the joint's limits (rg::PlatformGeometry) and to what the drive's
// wire ranges can carry. Pure and allocation-free.

#include <array>

#include "control/platform_geometry.h"
#include "core/joint_command.h"
#include "wire/can_config.h"
#include "wire/quantize.h"
#include "wire/wire_clamps.h"

namespace rg::hw {

inline constexpr int kCommandJoints = kArmJoints + kFingerJoints;  // arm first, then fingers

struct JointLimits {
  Range q, qd, tau, kp, kd;
};

struct LimitResult {
  int non_finite = -1;  // first joint (0..6 arm, 7..14 fingers) with a NaN/inf field, else -1
  int clamped = 0;      // fields changed by clamping
  std::array<int, kCommandJoints> clamped_by_joint{};
  ClampCounts by_kind;  // the same fields by kind (wire_clamps.h)
};

class CommandLimiter {
 public:
  CommandLimiter(const PlatformGeometry& geometry, const CanConfig& config);

  // Clamps `command` in place. When a field is not finite the command must not be sent.
  LimitResult apply(JointCommand& command) const;
  const JointLimits& limits(int joint) const { return limits_[joint]; }

 private:
  std::array<JointLimits, kCommandJoints> limits_{};
};

// "arm j3", "left finger MCP".
const char* command_joint_name(int joint);

}  // namespace rg::hw
