#include "control/arm_tracker.h"

#include "control/gravity_compensation.h"

namespace rg {

bool ArmTracker::track(const CartesianSample& palm, const std::array<double, kArmJoints>& q,
                       const ArmPayload& payload, JointCommand& command) {
  const ArmIkResult ik = solve_arm_ik_horizontal(arm_, palm.p, palm.yaw);
  last_status_ = ik.status;
  ArmVector qd_des = ArmVector::Zero();
  if (ik.success) {
    last_q_ = ik.q;
    has_last_ = true;
    // the time derivative of the IK solution (swivel held at zero), so qd_des agrees with q_des
    if (!solve_arm_ik_velocity(arm_, ik.q, palm.v, Eigen::Vector3d(0, 0, palm.yaw_rate), qd_des)) {
      qd_des.setZero();  // near a straight elbow: position tracking only
    }
  } else if (!has_last_) {
    last_q_ = to_arm_vector(q);
    has_last_ = true;
  }
  ArmVector tau_g = ArmVector::Zero();
  if (gains_.gravity_compensation) tau_g = gravity_torques(arm_, to_arm_vector(q), payload);
  for (int i = 0; i < kArmJoints; ++i) {
    command.arm[i] = {last_q_[i], qd_des[i], gains_.kp[i], gains_.kd[i], tau_g[i]};
  }
  return ik.success;
}

}  // namespace rg
