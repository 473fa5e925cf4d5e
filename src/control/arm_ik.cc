#include "control/arm_ik.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace rg {

namespace {

// a few ulps of slack so a target exactly at full reach still solves.
constexpr double kReachTolerance = 1e-12;
constexpr double kLimitTolerance = 1e-12;
// below this horizontal offset [m] of W from S the shoulder yaw is ill-defined.
constexpr double kVerticalEpsilon = 1e-9;

}  // namespace

const char* to_string(ArmIkStatus status) {
  switch (status) {
    case ArmIkStatus::kOk:
      return "ok";
    case ArmIkStatus::kTooFar:
      return "unreachable: too far";
    case ArmIkStatus::kTooNear:
      return "unreachable: too near";
    case ArmIkStatus::kJointLimit:
      return "joint outside its limits";
    case ArmIkStatus::kInvalidInput:
      return "invalid input";
  }
  return "unknown";
}

Eigen::Matrix3d horizontal_palm_rotation(double yaw) { return rotation_z(yaw); }

namespace {

// q1..q4 of the shoulder and elbow that put the wrist centre at S + d (|d| = dist, within
// reach), the shoulder-elbow-wrist triangle turned by `swivel` about S-W; returns R_0_3.
Eigen::Matrix3d shoulder_and_elbow(const ArmGeometry& arm, const Eigen::Vector3d& d, double dist,
                                   const Eigen::Matrix3d& palm_rotation, double swivel,
                                   ArmVector& q) {
  const double l1 = arm.upper_arm, l2 = arm.forearm;
  const double horizontal = std::hypot(d.x(), d.y());
  q[0] = horizontal > kVerticalEpsilon ? std::atan2(d.y(), d.x())
                                       : std::atan2(palm_rotation(1, 0), palm_rotation(0, 0));
  q[2] = 0.0;
  // planar two-link in the arm's vertical plane: elevation of W, then the elbow bend.
  const double elevation = std::atan2(d.z(), horizontal);
  const double c4 = std::clamp((dist * dist - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  q[3] = std::acos(c4);
  // the upper arm rises above the S-W line by beta because the forearm bends down.
  const double beta = std::atan2(l2 * std::sin(q[3]), l1 + l2 * c4);
  q[1] = -(elevation + beta);

  Eigen::Matrix3d r03 = rotation_z(q[0]) * rotation_y(q[1]);
  if (swivel != 0.0) {
    // turn the shoulder-elbow-wrist triangle about S-W: W stays, the elbow leaves the plane;
    // R_0_3 = Rz(q1) Ry(q2) Rx(q3) is then read back as yaw-pitch-roll (|q2| < pi/2 branch).
    r03 = Eigen::AngleAxisd(swivel, d / dist).toRotationMatrix() * r03;
    q[0] = std::atan2(r03(1, 0), r03(0, 0));
    q[1] = std::asin(std::clamp(-r03(2, 0), -1.0, 1.0));
    q[2] = std::atan2(r03(2, 1), r03(2, 2));
  }
  return r03;
}

// q5..q7 of the spherical wrist, R_4_7 = Ry(q5) Rz(q6) Rx(q7), for the palm's rotation.
void spherical_wrist(const Eigen::Matrix3d& r03, const Eigen::Matrix3d& palm_rotation,
                     ArmVector& q) {
  const Eigen::Matrix3d r04 = r03 * rotation_y(q[3]);
  const Eigen::Matrix3d m = r04.transpose() * palm_rotation;
  const double c6 = std::hypot(m(0, 0), m(2, 0));
  q[5] = std::atan2(m(1, 0), c6);
  if (c6 > 1e-12) {
    q[4] = std::atan2(-m(2, 0), m(0, 0));
    q[6] = std::atan2(-m(1, 2), m(1, 1));
  } else {
    // wrist singularity: only q5 +/- q7 is defined; put it all on q5.
    q[4] = std::atan2(m(0, 2), m(2, 2));
    q[6] = 0.0;
  }
}

}  // namespace

ArmIkResult solve_arm_ik(const ArmGeometry& arm, const Eigen::Vector3d& palm_world,
                         const Eigen::Matrix3d& palm_rotation, double swivel) {
  ArmIkResult result;
  if (!palm_world.allFinite() || !palm_rotation.allFinite() || !std::isfinite(swivel)) {
    return result;
  }
  const Eigen::Vector3d s(arm.shoulder_world[0], arm.shoulder_world[1], arm.shoulder_world[2]);
  const Eigen::Vector3d w = palm_world - palm_rotation.col(0) * arm.wrist_to_palm;
  const Eigen::Vector3d d = w - s;
  const double dist = d.norm();
  if (dist > arm.upper_arm + arm.forearm + kReachTolerance) {
    result.status = ArmIkStatus::kTooFar;
    return result;
  }
  if (dist < std::abs(arm.upper_arm - arm.forearm) - kReachTolerance || dist < kVerticalEpsilon) {
    result.status = ArmIkStatus::kTooNear;
    return result;
  }
  ArmVector q = ArmVector::Zero();
  const Eigen::Matrix3d r03 = shoulder_and_elbow(arm, d, dist, palm_rotation, swivel, q);
  spherical_wrist(r03, palm_rotation, q);
  result.q = q;
  for (int i = 0; i < kArmJoints; ++i) {
    if (q[i] < arm.q_min[i] - kLimitTolerance || q[i] > arm.q_max[i] + kLimitTolerance) {
      result.status = ArmIkStatus::kJointLimit;
      result.limit_joint = i;
      return result;
    }
  }
  result.success = true;
  result.status = ArmIkStatus::kOk;
  return result;
}

ArmIkResult solve_arm_ik_horizontal(const ArmGeometry& arm, const Eigen::Vector3d& palm_world,
                                    double yaw, double swivel) {
  return solve_arm_ik(arm, palm_world, horizontal_palm_rotation(yaw), swivel);
}

bool solve_arm_ik_velocity(const ArmGeometry& arm, const ArmVector& q,
                           const Eigen::Vector3d& linear_velocity,
                           const Eigen::Vector3d& angular_velocity, ArmVector& qd) {
  qd.setZero();
  const ArmJacobian j = palm_jacobian(arm, q);
  // drop the q3 column: the rule holds the swivel at zero.
  Eigen::Matrix<double, 6, 6> a;
  a << j.leftCols<2>(), j.rightCols<4>();
  Eigen::Matrix<double, 6, 1> twist;
  twist << linear_velocity, angular_velocity;
  Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(a);
  // columns are O(0.1-1) in m/rad or unit axes, so a pivot below 1e-6 marks a singularity.
  lu.setThreshold(1e-6);
  if (!lu.isInvertible() || !twist.allFinite()) return false;
  const Eigen::Matrix<double, 6, 1> x = lu.solve(twist);
  if (!x.allFinite()) return false;
  qd << x.head<2>(), 0.0, x.tail<4>();
  return true;
}

}  // namespace rg
