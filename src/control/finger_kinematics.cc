#include "control/finger_kinematics.h"

#include <algorithm>
#include <cmath>

#include "control/arm_kinematics.h"

namespace rg {

namespace {

Eigen::Vector3d finger_base(const FingerGeometry& g, Finger finger) {
  return Eigen::Vector3d(g.base_x, finger_side(finger) * g.base_half_spacing, 0.0);
}

}  // namespace

double finger_side(Finger finger) { return finger == kLeft ? 1.0 : -1.0; }

FingerVector finger_joints(const std::array<double, kFingerJoints>& finger_q, Finger finger) {
  FingerVector q;
  const int offset = static_cast<int>(finger) * kFingerJointsPerFinger;
  for (int i = 0; i < kFingerJointsPerFinger; ++i) q[i] = finger_q[offset + i];
  return q;
}

FingerFrames finger_forward_kinematics(const FingerGeometry& g, Finger finger,
                                       const FingerVector& q) {
  // flexion axis is -side * z: left (0, 0, -1), right (0, 0, +1).
  const double flex_sign = -finger_side(finger);
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  FingerFrames f;

  const Eigen::Matrix3d r_abd = rotation_y(q[kAbd]);
  f.joint_origin[kAbd] = finger_base(g, finger);
  f.joint_axis[kAbd] = Eigen::Vector3d::UnitY();

  const Eigen::Vector3d flex_axis = r_abd * Eigen::Vector3d(0.0, 0.0, flex_sign);
  f.joint_origin[kMcp] = f.joint_origin[kAbd] + r_abd * (g.abd_to_mcp * ex);
  const Eigen::Matrix3d r_mcp = r_abd * rotation_z(flex_sign * q[kMcp]);
  f.joint_origin[kPip] = f.joint_origin[kMcp] + r_mcp * (g.proximal * ex);
  const Eigen::Matrix3d r_pip = r_mcp * rotation_z(flex_sign * q[kPip]);
  f.joint_origin[kDip] = f.joint_origin[kPip] + r_pip * (g.middle * ex);
  f.distal_rotation = r_pip * rotation_z(flex_sign * q[kDip]);
  f.tip = f.joint_origin[kDip] + f.distal_rotation * (g.distal * ex);
  f.joint_axis[kMcp] = f.joint_axis[kPip] = f.joint_axis[kDip] = flex_axis;

  // z_f points to the other finger: -y_link on the left, +y_link on the right.
  const Eigen::Vector3d x_f = f.distal_rotation.col(0);
  const Eigen::Vector3d z_f = -finger_side(finger) * f.distal_rotation.col(1);
  f.sensor_rotation.col(0) = x_f;
  f.sensor_rotation.col(1) = z_f.cross(x_f);
  f.sensor_rotation.col(2) = z_f;
  return f;
}

FingerJacobian fingertip_jacobian(const FingerFrames& frames) {
  FingerJacobian j;
  for (int i = 0; i < kFingerJointsPerFinger; ++i) {
    j.col(i) = frames.joint_axis[i].cross(frames.tip - frames.joint_origin[i]);
  }
  return j;
}

FingerJacobian fingertip_jacobian(const FingerGeometry& g, Finger finger, const FingerVector& q) {
  return fingertip_jacobian(finger_forward_kinematics(g, finger, q));
}

Eigen::Vector3d contact_direction(double theta, double phi) {
  const double cp = std::cos(phi);
  return Eigen::Vector3d(std::sin(theta) * cp, std::sin(phi), std::cos(theta) * cp);
}

ContactAngles contact_angles(const Eigen::Vector3d& direction_sensor) {
  const Eigen::Vector3d n = direction_sensor.normalized();
  return {std::atan2(n.x(), n.z()), std::asin(std::clamp(n.y(), -1.0, 1.0))};
}

Eigen::Matrix3d contact_frame(double theta, double phi) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(phi), sp = std::sin(phi);
  Eigen::Matrix3d r;
  // columns: dn/dtheta normalised, dn/dphi, n.
  r << ct, -st * sp, st * cp,  //
      0.0, cp, sp,             //
      -st, -ct * sp, ct * cp;
  return r;
}

Eigen::Vector3d contact_point(const FingerGeometry& g, const FingerFrames& frames, double theta,
                              double phi) {
  return frames.tip + g.tip_radius * (frames.sensor_rotation * contact_direction(theta, phi));
}

double fingertip_angle(const FingerGeometry& g, Finger finger, const FingerFrames& frames) {
  const Eigen::Vector3d v = frames.tip - finger_base(g, finger);
  const double inward = -finger_side(finger) * v.y();
  return std::atan2(v.x(), inward);
}

double fingertip_angle(const FingerGeometry& g, Finger finger, const FingerVector& q) {
  return fingertip_angle(g, finger, finger_forward_kinematics(g, finger, q));
}

}  // namespace rg
