#pragma once
// Kinematics of one finger of the gripper in the gripper frame (pure, allocation-free).
//
// Gripper frame (docs/design.md, "Frames"): origin at the palm, x forward, y from the right finger
// to the left finger, z up when horizontal. Lengths in metres, angles in radians.
//
// Finger model, joint order [abd, mcp, pip, dip] (FingerJoint):
//   base (abduction axis) at (base_x, +base_half_spacing, 0) for the left finger, -y for the right;
//   abd rotates about the gripper +y axis for both fingers (positive tilts the finger down, -z);
//   then abd_to_mcp along the abd link's x to MCP; MCP, PIP and DIP flex about the link's
//   (0, 0, -1) axis on the LEFT finger and (0, 0, +1) on the RIGHT, so positive flexion closes
//   both fingers towards each other; proximal (MCP -> PIP), middle (PIP -> DIP), and the fingertip
//   sphere centre lies distal ahead of DIP along the distal link's x.
//
// Fingertip sensor frame, origin at the sphere centre: x_f = distal link +x (forward),
// z_f = inward, towards the other finger (left: -y_link, right: +y_link), y_f = z_f x x_f.
//
// Contact location on the sphere, in the sensor frame:
//   n(theta, phi) = (sin(theta) cos(phi), sin(phi), cos(theta) cos(phi)),
//   theta = atan2(n_x, n_z), phi = asin(n_y); contact point = centre + tip_radius * n.
// theta = phi = 0 is the inward face of the fingertip; theta > 0 moves towards its forward axis.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "control/platform_geometry.h"

namespace rg {

using FingerVector = Eigen::Matrix<double, kFingerJointsPerFinger, 1>;
// d(fingertip centre)/dq [m/rad], gripper frame, columns in FingerJoint order.
using FingerJacobian = Eigen::Matrix<double, 3, kFingerJointsPerFinger>;

// Finger forward kinematics, all in the gripper frame.
struct FingerFrames {
  // a point on each joint's axis [m] (abd: the base; then the MCP, PIP, DIP joints).
  std::array<Eigen::Vector3d, kFingerJointsPerFinger> joint_origin;
  std::array<Eigen::Vector3d, kFingerJointsPerFinger> joint_axis;  // unit, rotation positive
  Eigen::Matrix3d distal_rotation;  // the distal link's frame (x along the link)
  Eigen::Vector3d tip;              // fingertip sphere centre [m]
  Eigen::Matrix3d sensor_rotation;  // fingertip sensor frame axes (columns x_f, y_f, z_f)
};

// +1 for the left finger, -1 for the right: the sign of the finger base's gripper y.
double finger_side(Finger finger);

FingerFrames finger_forward_kinematics(const FingerGeometry& g, Finger finger,
                                       const FingerVector& q);
// the finger's 4 joints [rad] out of RobotState::finger_q (left finger first).
FingerVector finger_joints(const std::array<double, kFingerJoints>& finger_q, Finger finger);

// 3x4 positional Jacobian of the fingertip sphere centre, gripper frame.
FingerJacobian fingertip_jacobian(const FingerFrames& frames);
FingerJacobian fingertip_jacobian(const FingerGeometry& g, Finger finger, const FingerVector& q);

// unit contact direction n(theta, phi) in the fingertip sensor frame, and its inverse.
Eigen::Vector3d contact_direction(double theta, double phi);
struct ContactAngles {
  double theta = 0.0;  // [rad]
  double phi = 0.0;    // [rad]
};
ContactAngles contact_angles(const Eigen::Vector3d& direction_sensor);
// The contact frame of SensorFrame::tip[i].force, as columns in the fingertip sensor frame:
// z = n (outward normal at the contact), x along increasing theta, y along increasing phi.
Eigen::Matrix3d contact_frame(double theta, double phi);
// contact point on the fingertip surface [m], gripper frame.
Eigen::Vector3d contact_point(const FingerGeometry& g, const FingerFrames& frames, double theta,
                              double phi);

// Fingertip angle q_tip of the paper's eq. (6) [rad]: the angle, in the gripper x-y plane,
// between the inward lateral direction (towards the other finger: -y for the left finger, +y for
// the right) and the vector from the finger base to the fingertip centre, projected onto that
// plane. atan2(forward component, inward component): a straight open finger reads pi/2; it
// decreases as the finger wraps towards the other finger (0 when the tip is straight inward of the
// base), and exceeds pi/2 when the finger opens outward.
double fingertip_angle(const FingerGeometry& g, Finger finger, const FingerFrames& frames);
double fingertip_angle(const FingerGeometry& g, Finger finger, const FingerVector& q);

}  // namespace rg
