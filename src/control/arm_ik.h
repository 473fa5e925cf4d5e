#pragma once
// Analytic inverse kinematics of the 7-DoF arm for a palm pose (pure, allocation-free, no throw).
//
// The arm is redundant by one degree (the elbow's swivel about the shoulder-wrist line); the
// caller chooses the swivel (control/arm_swivel.h does, within the joint limits) and this solver
// resolves the remaining branches by one fixed rule:
//   - the swivel angle turns the elbow about the S-W line from its zero-swivel place, where
//     q3 = 0 and the elbow stays in the vertical plane through S and W (positive: right-handed
//     about S->W);
//   - q1 = atan2(W_y - S_y, W_x - S_x) (the arm faces the wrist centre; if W is straight above or
//     below S, q1 takes the yaw of the palm's x axis instead);
//   - elbow up: q4 = +acos(...) >= 0, the forearm bent downward, the elbow above the S-W line;
//   - wrist not flipped: R_4_7 = R_0_4^T R_des = Ry(q5) Rz(q6) Rx(q7) with |q6| <= pi/2 (at
//     |q6| = pi/2, the wrist singularity, q7 = 0).
// The wrist centre is W = P - R_des (wrist_to_palm, 0, 0). Positions in metres, world frame;
// angles in radians. For a horizontal gripper with yaw psi and |psi - q1| <= pi/2 this gives
// q5 = -(q2 + q4), q6 = psi - q1, q7 = 0; further off the heading q5 and q7 turn by pi instead
// (usually past q5's limits).

#include <Eigen/Core>

#include "control/arm_kinematics.h"
#include "control/platform_geometry.h"

namespace rg {

enum class ArmIkStatus : int {
  kOk = 0,
  kTooFar,        // |W - S| > upper_arm + forearm
  kTooNear,       // |W - S| < |upper_arm - forearm|
  kJointLimit,    // a solution exists but joint limit_joint leaves [q_min, q_max]
  kInvalidInput,  // a non-finite input
};

const char* to_string(ArmIkStatus status);

struct ArmIkResult {
  bool success = false;
  ArmIkStatus status = ArmIkStatus::kInvalidInput;
  // the joint angles of the rule [rad]; filled in for kOk and kJointLimit (for diagnostics).
  ArmVector q = ArmVector::Zero();
  int limit_joint = -1;  // 0-based index of the first joint out of its limits, or -1
};

// gripper rotation for a horizontal grasp with approach yaw [rad] about world z:
// x = (cos yaw, sin yaw, 0), z = world up.
Eigen::Matrix3d horizontal_palm_rotation(double yaw);

// palm origin [m, world] and gripper rotation (columns x, y, z in the world); swivel [rad].
ArmIkResult solve_arm_ik(const ArmGeometry& arm, const Eigen::Vector3d& palm_world,
                         const Eigen::Matrix3d& palm_rotation, double swivel = 0.0);
ArmIkResult solve_arm_ik_horizontal(const ArmGeometry& arm, const Eigen::Vector3d& palm_world,
                                    double yaw, double swivel = 0.0);

// Joint velocities [rad/s] that move the palm with linear velocity [m/s] and angular velocity
// [rad/s] (both world frame) at configuration q while keeping the rule's q3 = 0 (qd3 = 0): the time
// derivative of the IK solution, so q_des and qd_des of a tracked trajectory agree. Solves the
// 6x6 system of the palm Jacobian without its q3 column. False (and qd zeroed) near a
// singularity of that system (a straight elbow, |q6| = pi/2).
bool solve_arm_ik_velocity(const ArmGeometry& arm, const ArmVector& q,
                           const Eigen::Vector3d& linear_velocity,
                           const Eigen::Vector3d& angular_velocity, ArmVector& qd);

}  // namespace rg
