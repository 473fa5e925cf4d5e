#pragma once
// Per-joint command of eq. (1): tau = kp (q_des - q) + kd (qd_des - qd) + tau_ff.
// The backend evaluates the law (sim: 1 kHz arm, 500 Hz fingers; hardware: motor drivers).

#include <array>

#include "core/joint_layout.h"

namespace rg {

struct JointTarget {
  double q_des = 0.0;   // [rad]
  double qd_des = 0.0;  // [rad/s]
  double kp = 0.0;      // [N m/rad]
  double kd = 0.0;      // [N m s/rad]
  double tau_ff = 0.0;  // [N m]
};

struct JointCommand {
  std::array<JointTarget, kArmJoints> arm{};
  std::array<JointTarget, kFingerJoints> finger{};  // left finger first, as RobotState
};

}  // namespace rg
