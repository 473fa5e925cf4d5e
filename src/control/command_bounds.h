#pragma once
// The controller's output boundary: every command it returns is finite and inside the platform's
// limits (PlatformGeometry: joint range, speed, torque; gains not negative), the same limits
// hw::CommandLimiter enforces before the wire. A joint whose target is not finite holds its last
// good target (with no feed-forward); the rest is clamped. Pure, no allocation.

#include <array>

#include "control/platform_geometry.h"
#include "core/joint_command.h"
#include "core/robot_state.h"

namespace rg {

class CommandBounds {
 public:
  explicit CommandBounds(const PlatformGeometry& geometry);

  // `fallback`: the measured joint positions, held by a joint with no good target yet.
  void apply(JointCommand& command, const RobotState& fallback);
  // Fields changed (clamped or replaced) so far: 0 in every plausible run.
  long corrections() const { return corrections_; }

 private:
  struct Limits {
    double q_min, q_max, qd_max, tau_max;
  };
  std::array<Limits, kArmJoints + kFingerJoints> limits_{};
  std::array<JointTarget, kArmJoints + kFingerJoints> last_good_{};
  std::array<bool, kArmJoints + kFingerJoints> have_good_{};
  long corrections_ = 0;
};

}  // namespace rg
