#include "control/arm_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace rg {
namespace {

// angle of R_a^T R_b [rad].
double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(0.5 * ((a.transpose() * b).trace() - 1.0), -1.0, 1.0);
  // acos loses precision near 0; use the skew part there.
  const Eigen::Matrix3d d = a.transpose() * b;
  const double s =
      0.5 * Eigen::Vector3d(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1)).norm();
  return std::atan2(s, c);
}

struct SweepCounts {
  int total = 0;
  int solved = 0;
  int too_far = 0;
};

// IK then FK over a grid of horizontal grasp poses; every solved pose must round-trip and obey
// the documented rule.
SweepCounts sweep_horizontal(const ArmGeometry& arm, double x0, double x1, double y0, double y1,
                             double z0, double z1, double yaw0, double yaw1, int n) {
  SweepCounts counts;
  auto lerp = [n](double a, double b, int i) { return a + (b - a) * i / (n - 1); };
  for (int ix = 0; ix < n; ++ix) {
    for (int iy = 0; iy < n; ++iy) {
      for (int iz = 0; iz < n; ++iz) {
        for (int iw = 0; iw < n; ++iw) {
          const Eigen::Vector3d p(lerp(x0, x1, ix), lerp(y0, y1, iy), lerp(z0, z1, iz));
          const double yaw = lerp(yaw0, yaw1, iw);
          ++counts.total;
          const ArmIkResult r = solve_arm_ik_horizontal(arm, p, yaw);
          if (r.status == ArmIkStatus::kTooFar) ++counts.too_far;
          if (!r.success) continue;
          ++counts.solved;
          const FramePose pose = palm_pose(arm, r.q);
          EXPECT_LT((pose.p - p).norm(), 1e-6) << p.transpose() << " yaw " << yaw;
          EXPECT_LT(rotation_error(pose.R, horizontal_palm_rotation(yaw)), 1e-6)
              << p.transpose() << " yaw " << yaw;
          EXPECT_EQ(r.q[2], 0.0);
          EXPECT_GE(r.q[3], 0.0);
          EXPECT_LE(std::abs(r.q[5]), std::numbers::pi / 2);
          // horizontal grasp: the closed form of the header.
          EXPECT_NEAR(r.q[4], -(r.q[1] + r.q[3]), 1e-9);
          EXPECT_NEAR(r.q[5], yaw - r.q[0], 1e-9);
          EXPECT_NEAR(r.q[6], 0.0, 1e-9);
        }
      }
    }
  }
  return counts;
}

TEST(ArmIk, HorizontalGraspWorkspaceRoundTrips) {
  const ArmGeometry arm;
  // the table-top grasp workspace in front of the shoulder, 9^4 poses. At table height the palm
  // reaches x = 0.651 m straight ahead (0.6 m arm + 0.097 m wrist-to-palm), so the box stops at
  // 0.60 m; its far corners (|y| = 0.25 m, low z) are still out of reach.
  const SweepCounts c = sweep_horizontal(arm, 0.35, 0.60, -0.25, 0.25, 0.72, 0.90, -0.6, 0.6, 9);
  EXPECT_GE(c.solved, 0.95 * c.total) << c.solved << " of " << c.total;
}

TEST(ArmIk, FarTableTopPosesFailOnlyOnReach) {
  // x 0.35-0.75 m spans beyond the 0.6 m shoulder-wrist reach (plus 0.097 m to the palm) at table
  // height; every pose this box loses is lost to reach, none to a joint limit.
  const ArmGeometry arm;
  const SweepCounts c = sweep_horizontal(arm, 0.35, 0.75, -0.25, 0.25, 0.72, 0.90, -0.6, 0.6, 9);
  EXPECT_EQ(c.solved + c.too_far, c.total);
  std::printf("x 0.35-0.75 box: %d of %d reachable, %d too far\n", c.solved, c.total, c.too_far);
}

TEST(ArmIk, GeneralOrientationRoundTrips) {
  // FK of random in-limit configurations that obey the rule (q3 = 0, q4 >= 0, |q6| < pi/2) must
  // come back exactly through the general solver.
  const ArmGeometry arm;
  std::mt19937 rng(7);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    ArmVector q;
    for (int i = 0; i < kArmJoints; ++i) {
      q[i] = std::uniform_real_distribution<double>(arm.q_min[i], arm.q_max[i])(rng);
    }
    q[2] = 0.0;
    q[3] = std::uniform_real_distribution<double>(0.05, arm.q_max[3])(rng);
    // the rule faces the arm towards W; a wrist folded back over the shoulder is the other
    // (q1 + pi) solution, so leave those out.
    const ArmFrames f = arm_forward_kinematics(arm, q);
    if ((f.wrist_centre - f.shoulder).dot(Eigen::Vector3d(std::cos(q[0]), std::sin(q[0]), 0)) <
        0.01) {
      continue;
    }
    const FramePose pose = f.palm;
    const ArmIkResult r = solve_arm_ik(arm, pose.p, pose.R);
    ASSERT_TRUE(r.success) << to_string(r.status) << " at trial " << trial;
    const FramePose back = palm_pose(arm, r.q);
    EXPECT_LT((back.p - pose.p).norm(), 1e-9);
    EXPECT_LT(rotation_error(back.R, pose.R), 1e-9);
    EXPECT_LT((r.q - q).norm(), 1e-6) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(ArmIk, OutOfReachFails) {
  const ArmGeometry arm;
  const Eigen::Vector3d s(arm.shoulder_world[0], arm.shoulder_world[1], arm.shoulder_world[2]);
  const double reach = arm.upper_arm + arm.forearm + arm.wrist_to_palm;
  ArmIkResult r = solve_arm_ik_horizontal(arm, s + Eigen::Vector3d(reach + 0.01, 0, 0), 0.0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, ArmIkStatus::kTooFar);
  // exactly at full stretch still solves (the arm straight along +x).
  r = solve_arm_ik_horizontal(arm, s + Eigen::Vector3d(reach, 0, 0), 0.0);
  EXPECT_TRUE(r.success) << to_string(r.status);
  EXPECT_LT(r.q.norm(), 1e-6);
  // wrist centre on the shoulder.
  r = solve_arm_ik_horizontal(arm, s + Eigen::Vector3d(arm.wrist_to_palm, 0, 0), 0.0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, ArmIkStatus::kTooNear);
}

TEST(ArmIk, JointLimitIsReported) {
  const ArmGeometry arm;
  const Eigen::Vector3d s(arm.shoulder_world[0], arm.shoulder_world[1], arm.shoulder_world[2]);
  // reachable position, but the gripper yawed ~1.55 rad off the arm's heading: past q6's 1.5.
  ArmIkResult r = solve_arm_ik_horizontal(arm, s + Eigen::Vector3d(0.5, 0, -0.1), 1.35);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, ArmIkStatus::kJointLimit);
  EXPECT_EQ(r.limit_joint, 5);
  EXPECT_GT(r.q[5], arm.q_max[5]);
  EXPECT_LE(r.q[5], std::numbers::pi / 2);
  // beyond pi/2 off the heading the non-flipped wrist turns q5 and q7 by pi instead, and q5
  // leaves its range first.
  r = solve_arm_ik_horizontal(arm, s + Eigen::Vector3d(0.5, 0, -0.1), 2.0);
  EXPECT_EQ(r.status, ArmIkStatus::kJointLimit);
  EXPECT_EQ(r.limit_joint, 4);
  EXPECT_LE(std::abs(r.q[5]), std::numbers::pi / 2);
}

TEST(ArmIk, NonFiniteInputFails) {
  const ArmGeometry arm;
  const ArmIkResult r = solve_arm_ik_horizontal(arm, Eigen::Vector3d(std::nan(""), 0.0, 0.8), 0.0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, ArmIkStatus::kInvalidInput);
}

TEST(ArmIk, WristSingularityStillReachesThePose) {
  const ArmGeometry arm;
  ArmVector q = ArmVector::Zero();
  q[1] = 0.3;
  q[3] = 0.8;
  q[5] = std::numbers::pi / 2;  // outside the joint limit, but the decomposition must hold
  q[4] = 0.4;
  const FramePose pose = palm_pose(arm, q);
  const ArmIkResult r = solve_arm_ik(arm, pose.p, pose.R);
  EXPECT_EQ(r.status, ArmIkStatus::kJointLimit);
  const FramePose back = palm_pose(arm, r.q);
  EXPECT_LT((back.p - pose.p).norm(), 1e-9);
  EXPECT_LT(rotation_error(back.R, pose.R), 1e-7);
}

TEST(ArmIk, VelocityIsTheDerivativeOfTheSolution) {
  // along a smooth palm path, qd from solve_arm_ik_velocity matches finite differences of IK.
  const ArmGeometry arm;
  auto path = [](double t) {
    return Eigen::Vector3d(0.45 + 0.1 * std::sin(t), 0.1 * std::cos(1.3 * t), 0.8 + 0.05 * t);
  };
  auto path_velocity = [](double t) {
    return Eigen::Vector3d(0.1 * std::cos(t), -0.13 * std::sin(1.3 * t), 0.05);
  };
  auto yaw = [](double t) { return 0.3 * std::sin(0.7 * t); };
  auto yaw_rate = [](double t) { return 0.21 * std::cos(0.7 * t); };
  constexpr double kH = 1e-6;
  for (double t = 0.0; t < 2.0; t += 0.1) {
    const ArmIkResult r = solve_arm_ik_horizontal(arm, path(t), yaw(t));
    ASSERT_TRUE(r.success) << to_string(r.status);
    ArmVector qd;
    ASSERT_TRUE(
        solve_arm_ik_velocity(arm, r.q, path_velocity(t), Eigen::Vector3d(0, 0, yaw_rate(t)), qd));
    const ArmVector fd = (solve_arm_ik_horizontal(arm, path(t + kH), yaw(t + kH)).q -
                          solve_arm_ik_horizontal(arm, path(t - kH), yaw(t - kH)).q) /
                         (2 * kH);
    EXPECT_LT((qd - fd).norm(), 1e-6) << "t " << t;
    EXPECT_EQ(qd[2], 0.0);
  }
  // a straight elbow is singular.
  ArmVector qd;
  EXPECT_FALSE(solve_arm_ik_velocity(arm, ArmVector::Zero(), Eigen::Vector3d(0.1, 0, 0),
                                     Eigen::Vector3d::Zero(), qd));
  EXPECT_EQ(qd, ArmVector::Zero());
}

}  // namespace
}  // namespace rg
