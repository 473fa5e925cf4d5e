#include "control/arm_tracker.h"

#include "control/gravity_compensation.h"

namespace rg {
namespace {

constexpr double kDerivativeStep = 1e-4;  // [s] of the sample's motion for qd_des

}  // namespace

bool ArmTracker::track(const CartesianSample& palm, const std::array<double, kArmJoints>& q,
                       const ArmPayload& payload, double dt, JointCommand& command) {
  const ArmIkResult ik = swivel_.solve(arm_, palm.p, palm.yaw, dt);
  last_status_ = ik.status;
  ArmVector qd_des = ArmVector::Zero();
  if (ik.success) {
    last_q_ = ik.q;
    has_last_ = true;
    const double s = swivel_.swivel();
    if (s == 0.0) {
      // the time derivative of the zero-swivel IK solution (q3 held at zero)
      if (!solve_arm_ik_velocity(arm_, ik.q, palm.v, Eigen::Vector3d(0, 0, palm.yaw_rate),
                                 qd_des)) {
        qd_des.setZero();  // near a straight elbow: position tracking only
      }
    } else {
      // at a held swivel: the derivative of the IK along the sample's motion
      const ArmIkResult ahead = solve_arm_ik_horizontal(
          arm_, palm.p + kDerivativeStep * palm.v, palm.yaw + kDerivativeStep * palm.yaw_rate, s);
      if (ahead.status == ArmIkStatus::kOk || ahead.status == ArmIkStatus::kJointLimit) {
        qd_des = (ahead.q - ik.q) / kDerivativeStep;
      }
    }
  } else {
    ++held_;
    if (!has_last_) {
      last_q_ = to_arm_vector(q);
      has_last_ = true;
    }
  }
  write(last_q_, qd_des, q, payload, command);
  return ik.success;
}

void ArmTracker::track_joints(const ArmVector& q_des, const ArmVector& qd_des,
                              const std::array<double, kArmJoints>& q, const ArmPayload& payload,
                              JointCommand& command) {
  last_q_ = q_des;
  has_last_ = true;
  write(q_des, qd_des, q, payload, command);
}

void ArmTracker::write(const ArmVector& q_des, const ArmVector& qd_des,
                       const std::array<double, kArmJoints>& q, const ArmPayload& payload,
                       JointCommand& command) const {
  ArmVector tau_g = ArmVector::Zero();
  if (gains_.gravity_compensation) tau_g = gravity_torques(arm_, to_arm_vector(q), payload);
  for (int i = 0; i < kArmJoints; ++i) {
    command.arm[i] = {q_des[i], qd_des[i], gains_.kp[i], gains_.kd[i], tau_g[i]};
  }
}

}  // namespace rg
