#pragma once
// Joint-space state of the platform, as measured. SI units: rad, rad/s, N m, s.

#include <array>

#include "core/joint_layout.h"

namespace rg {

struct RobotState {
  double time = 0.0;  // [s] time of the measurement (simulated time in sim)

  // arm joints j1..j7 (3 shoulder, elbow, 3 wrist); tau is the applied joint torque.
  std::array<double, kArmJoints> arm_q{};
  std::array<double, kArmJoints> arm_qd{};
  std::array<double, kArmJoints> arm_tau{};

  // finger joints, left finger first, each [abduction, MCP, PIP, DIP]; flexion positive closes.
  // tau is the joint torque the cables apply (motor torques mapped through the coupling matrix).
  std::array<double, kFingerJoints> finger_q{};
  std::array<double, kFingerJoints> finger_qd{};
  std::array<double, kFingerJoints> finger_tau{};
};

}  // namespace rg
