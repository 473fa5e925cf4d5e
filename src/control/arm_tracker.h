#pragma once
// Turns a Cartesian palm sample (position, velocity, yaw; gripper horizontal) into the arm's
// joint targets of eq. (1): q_des from the analytic IK, qd_des from the palm Jacobian, and the
// gravity torques as tau_ff. When the IK fails (out of reach, a joint limit) the last good
// target is held, so the arm never receives a jump. Pure and allocation-free.

#include <array>

#include "control/arm_ik.h"
#include "control/cartesian_trajectory.h"
#include "control/gravity_compensation.h"
#include "core/joint_command.h"

namespace rg {

struct ArmGains {
  std::array<double, kArmJoints> kp{};
  std::array<double, kArmJoints> kd{};
  bool gravity_compensation = true;
};

class ArmTracker {
 public:
  ArmTracker(const ArmGeometry& arm, const ArmGains& gains) : arm_(arm), gains_(gains) {}

  // Fills command.arm for the palm sample; `q` is the measured arm position (for gravity
  // torques), `payload` a grasped object. Returns false when the IK failed and the last target
  // was held.
  bool track(const CartesianSample& palm, const std::array<double, kArmJoints>& q,
             const ArmPayload& payload, JointCommand& command);
  // Forget the last target (a new run); the next failing IK then holds the measured pose.
  void reset() { has_last_ = false; }
  ArmIkStatus last_status() const { return last_status_; }

 private:
  ArmGeometry arm_;
  ArmGains gains_;
  ArmVector last_q_ = ArmVector::Zero();
  bool has_last_ = false;
  ArmIkStatus last_status_ = ArmIkStatus::kOk;
};

}  // namespace rg
