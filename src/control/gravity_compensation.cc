#include "control/gravity_compensation.h"

namespace rg {

Eigen::Vector3d link_com_world(const ArmGeometry& arm, const ArmFrames& frames, int link) {
  const auto& c = arm.link_com[link];
  return frames.joint_origin.col(link) +
         frames.link_rotation[link] * Eigen::Vector3d(c[0], c[1], c[2]);
}

ArmVector gravity_torques(const ArmGeometry& arm, const ArmFrames& frames,
                          const ArmPayload& payload, double g) {
  // tau_j = sum_{i >= j} (z_j x (c_i - o_j)) . (m_i g e_z): each weight's moment about axis j.
  std::array<Eigen::Vector3d, kArmJoints> com;
  for (int i = 0; i < kArmJoints; ++i) com[i] = link_com_world(arm, frames, i);
  const Eigen::Vector3d payload_com = frames.palm.p + frames.palm.R * payload.com_gripper;

  ArmVector tau;
  for (int j = 0; j < kArmJoints; ++j) {
    const Eigen::Vector3d z = frames.joint_axis.col(j);
    const Eigen::Vector3d o = frames.joint_origin.col(j);
    Eigen::Vector3d moment = payload.mass * (payload_com - o);
    for (int i = j; i < kArmJoints; ++i) moment += arm.link_mass[i] * (com[i] - o);
    tau[j] = g * z.cross(moment).z();
  }
  return tau;
}

ArmVector gravity_torques(const ArmGeometry& arm, const ArmVector& q, const ArmPayload& payload,
                          double g) {
  return gravity_torques(arm, arm_forward_kinematics(arm, q), payload, g);
}

double arm_potential_energy(const ArmGeometry& arm, const ArmVector& q, const ArmPayload& payload,
                            double g) {
  const ArmFrames f = arm_forward_kinematics(arm, q);
  double v = payload.mass * (f.palm.p + f.palm.R * payload.com_gripper).z();
  for (int i = 0; i < kArmJoints; ++i) v += arm.link_mass[i] * link_com_world(arm, f, i).z();
  return g * v;
}

}  // namespace rg
