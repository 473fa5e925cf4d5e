#pragma once
// Forward kinematics and the palm Jacobian of the 7-DoF arm (pure, allocation-free).
//
// Model (world z up, metres, radians): the shoulder centre S = ArmGeometry::shoulder_world holds
// joints 1-3; at q = 0 the arm points along world +x with every link frame aligned with the world.
//   R_0_7 = Rz(q1) Ry(q2) Rx(q3) Ry(q4) Ry(q5) Rz(q6) Rx(q7)
//   elbow (joint 4)         = S + R_0_3 (upper_arm, 0, 0)
//   wrist centre W (j5-j7)  = elbow + R_0_4 (forearm, 0, 0)
//   palm origin P           = W + R_0_7 (wrist_to_palm, 0, 0)
// The gripper frame is (P, R_0_7): x forward (approach), y towards the left finger, z up when the
// gripper is horizontal. Positive q2 tilts the arm down; positive q4 bends the forearm down.
// Link i (moving with joint i) has its frame origin on joint i: links 1-3 at S, link 4 at the
// elbow, links 5-7 at W (ArmGeometry::link_com is given in these frames).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "control/platform_geometry.h"

namespace rg {

using ArmVector = Eigen::Matrix<double, kArmJoints, 1>;
// rows 0-2 linear velocity of the palm origin [m/s per rad/s], rows 3-5 angular velocity
// [rad/s per rad/s], both in the world frame.
using ArmJacobian = Eigen::Matrix<double, 6, kArmJoints>;

// A rigid pose: position p and rotation R (columns are the frame's axes) in a parent frame.
struct FramePose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};

// Everything forward kinematics computes, in the world frame.
struct ArmFrames {
  // rotation of link i (i = 0..6 for j1..j7), R_0_i; link i moves with joint i.
  std::array<Eigen::Matrix3d, kArmJoints> link_rotation;
  Eigen::Matrix<double, 3, kArmJoints> joint_axis;    // unit axis of joint i, world frame
  Eigen::Matrix<double, 3, kArmJoints> joint_origin;  // a point on joint i's axis [m], world
  Eigen::Vector3d shoulder;                           // S [m]
  Eigen::Vector3d elbow;                              // joint 4 origin [m]
  Eigen::Vector3d wrist_centre;                       // W [m], joints 5-7 intersect here
  FramePose palm;                                     // gripper frame in the world
};

// elementary rotations [rad].
Eigen::Matrix3d rotation_x(double angle);
Eigen::Matrix3d rotation_y(double angle);
Eigen::Matrix3d rotation_z(double angle);

// joint axes in the frame of the joint's own link (the same as in the parent link's frame).
Eigen::Vector3d arm_joint_axis_local(int joint);

ArmVector arm_q_min(const ArmGeometry& arm);
ArmVector arm_q_max(const ArmGeometry& arm);
ArmVector to_arm_vector(const std::array<double, kArmJoints>& q);

ArmFrames arm_forward_kinematics(const ArmGeometry& arm, const ArmVector& q);
// the gripper frame (palm origin, R_0_7) in the world.
FramePose palm_pose(const ArmGeometry& arm, const ArmVector& q);

// geometric Jacobian of the palm origin: [v; w] = J qd, world frame.
ArmJacobian palm_jacobian(const ArmFrames& frames);
ArmJacobian palm_jacobian(const ArmGeometry& arm, const ArmVector& q);
// geometric Jacobian of any point attached to link 7 (e.g. a grasped object's centre) [m], world.
ArmJacobian point_jacobian(const ArmFrames& frames, const Eigen::Vector3d& point_world);

}  // namespace rg
