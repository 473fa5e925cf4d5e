#pragma once
// The pose every run starts from and returns to: the arm at the scenario's home palm position
// (arm.home_palm, held horizontal at a yaw), the hand open in the controller's nominal tip pose.
// One place for the trial, the clutter episode and the emulator, so they cannot drift apart.

#include <array>

#include "control/arm_kinematics.h"
#include "control/platform_geometry.h"
#include "control/regrasp_planner.h"

namespace rg {

// The joint angles that put the palm at `palm` [m, world] horizontal at `yaw` [rad]. Throws
// rg::ConfigError naming arm.home_palm when no IK solution reaches it.
ArmVector home_arm_q(const ArmGeometry& arm, const std::array<double, 3>& palm, double yaw);

std::array<double, kArmJoints> to_joint_array(const ArmVector& q);

// Both fingers at `tip` (the controller's nominal_tip), each within its joint limits.
std::array<double, kFingerJoints> open_hand_q(const FingerGeometry& finger, const TipTarget& tip);

}  // namespace rg
