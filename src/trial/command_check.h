#pragma once
// The safety check of a trial's commands, before the backend clamps them: every field finite,
// gains not negative, q_des inside the joint's range, and the feed-forward torque inside what
// the joint's actuators can produce (arm: the motor's ctrlrange; finger: the eight motors' limit
// through the cable coupling, |tau_joint_i| <= sum_j |R_ji| tau_motor_max). A controller that
// leans on the backend's clamp is flagged here.

#include <mujoco/mujoco.h>

#include <array>
#include <string>

#include "core/joint_command.h"
#include "sim/platform_map.h"

namespace rg {

struct CommandLimits {
  std::array<double, kArmJoints + kFingerJoints> q_lo{}, q_hi{};  // [rad]
  std::array<double, kArmJoints + kFingerJoints> tau_max{};       // [N m] |tau_ff| bound
};

CommandLimits command_limits(const mjModel* m, const PlatformMap& map);

// Tolerances: 1e-9 rad / N m (a limit met exactly is fine).
class CommandCheck {
 public:
  explicit CommandCheck(const CommandLimits& limits) : limits_(limits) {}
  // Returns true when the command is inside the limits; counts and remembers the first failure.
  bool check(const JointCommand& cmd, double time);
  int violations() const { return violations_; }
  const std::string& first() const { return first_; }  // "t=1.234 s: finger 3 q_des 1.7 > 1.6"

 private:
  CommandLimits limits_;
  int violations_ = 0;
  std::string first_;
};

}  // namespace rg
