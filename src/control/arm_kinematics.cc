#include "control/arm_kinematics.h"

#include <cmath>

namespace rg {

Eigen::Matrix3d rotation_x(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Eigen::Matrix3d rotation_y(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Eigen::Matrix3d rotation_z(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

Eigen::Vector3d arm_joint_axis_local(int joint) {
  // z y x y y z x
  static constexpr int kAxis[kArmJoints] = {2, 1, 0, 1, 1, 2, 0};
  return Eigen::Vector3d::Unit(kAxis[joint]);
}

ArmVector arm_q_min(const ArmGeometry& arm) { return to_arm_vector(arm.q_min); }

ArmVector arm_q_max(const ArmGeometry& arm) { return to_arm_vector(arm.q_max); }

ArmVector to_arm_vector(const std::array<double, kArmJoints>& q) {
  ArmVector v;
  for (int i = 0; i < kArmJoints; ++i) v[i] = q[i];
  return v;
}

ArmFrames arm_forward_kinematics(const ArmGeometry& arm, const ArmVector& q) {
  ArmFrames f;
  f.shoulder = Eigen::Vector3d(arm.shoulder_world[0], arm.shoulder_world[1], arm.shoulder_world[2]);
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (int i = 0; i < kArmJoints; ++i) {
    const Eigen::Vector3d a = arm_joint_axis_local(i);
    if (a.x() == 1.0) {
      r = r * rotation_x(q[i]);
    } else if (a.y() == 1.0) {
      r = r * rotation_y(q[i]);
    } else {
      r = r * rotation_z(q[i]);
    }
    f.link_rotation[i] = r;
    f.joint_axis.col(i) = r * a;
  }
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  f.elbow = f.shoulder + f.link_rotation[2] * (arm.upper_arm * ex);
  f.wrist_centre = f.elbow + f.link_rotation[3] * (arm.forearm * ex);
  f.palm.R = f.link_rotation[6];
  f.palm.p = f.wrist_centre + f.palm.R * (arm.wrist_to_palm * ex);
  for (int i = 0; i < 3; ++i) f.joint_origin.col(i) = f.shoulder;
  f.joint_origin.col(3) = f.elbow;
  for (int i = 4; i < kArmJoints; ++i) f.joint_origin.col(i) = f.wrist_centre;
  return f;
}

FramePose palm_pose(const ArmGeometry& arm, const ArmVector& q) {
  return arm_forward_kinematics(arm, q).palm;
}

ArmJacobian point_jacobian(const ArmFrames& frames, const Eigen::Vector3d& point_world) {
  ArmJacobian j;
  for (int i = 0; i < kArmJoints; ++i) {
    const Eigen::Vector3d z = frames.joint_axis.col(i);
    j.block<3, 1>(0, i) = z.cross(point_world - frames.joint_origin.col(i));
    j.block<3, 1>(3, i) = z;
  }
  return j;
}

ArmJacobian palm_jacobian(const ArmFrames& frames) { return point_jacobian(frames, frames.palm.p); }

ArmJacobian palm_jacobian(const ArmGeometry& arm, const ArmVector& q) {
  return palm_jacobian(arm_forward_kinematics(arm, q));
}

}  // namespace rg
