#include "control/arm_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "support/random_joints.h"

namespace rg {
namespace {

using rg::testing::random_q;

// the rotation vector of R_a^T R_b, expressed in the world frame (small-angle, exact enough).
Eigen::Vector3d rotation_difference(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d d = b * a.transpose();
  return 0.5 * Eigen::Vector3d(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
}

TEST(ArmKinematics, ZeroConfigurationPointsAlongX) {
  const ArmGeometry arm;
  const ArmFrames f = arm_forward_kinematics(arm, ArmVector::Zero());
  const Eigen::Vector3d s(arm.shoulder_world[0], arm.shoulder_world[1], arm.shoulder_world[2]);
  const double reach = arm.upper_arm + arm.forearm + arm.wrist_to_palm;
  EXPECT_LT((f.palm.p - (s + Eigen::Vector3d(reach, 0, 0))).norm(), 1e-12);
  EXPECT_LT((f.elbow - (s + Eigen::Vector3d(arm.upper_arm, 0, 0))).norm(), 1e-12);
  EXPECT_LT((f.wrist_centre - (s + Eigen::Vector3d(arm.upper_arm + arm.forearm, 0, 0))).norm(),
            1e-12);
  EXPECT_TRUE(f.palm.R.isIdentity(1e-12));
  for (int i = 0; i < kArmJoints; ++i) EXPECT_TRUE(f.link_rotation[i].isIdentity(1e-12));
}

TEST(ArmKinematics, SignConventions) {
  const ArmGeometry arm;
  ArmVector q = ArmVector::Zero();
  // positive q2 tilts the arm down.
  q[1] = 0.3;
  EXPECT_LT(palm_pose(arm, q).p.z(), arm.shoulder_world[2]);
  // positive q1 swings the arm towards +y.
  q.setZero();
  q[0] = 0.3;
  EXPECT_GT(palm_pose(arm, q).p.y(), 0.0);
  // positive q4 bends the forearm down, leaving the elbow where it was.
  q.setZero();
  q[3] = 0.5;
  const ArmFrames f = arm_forward_kinematics(arm, q);
  EXPECT_NEAR(f.elbow.z(), arm.shoulder_world[2], 1e-12);
  EXPECT_LT(f.wrist_centre.z(), f.elbow.z());
}

TEST(ArmKinematics, JointAxesFollowTheChain) {
  const ArmGeometry arm;
  std::mt19937 rng(1);
  const ArmVector q = random_q(rng, arm);
  const ArmFrames f = arm_forward_kinematics(arm, q);
  // j1 is always world z; j4 and j5 are parallel (both about y of link 3 / link 4).
  EXPECT_LT((f.joint_axis.col(0) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((f.joint_axis.col(3) - f.joint_axis.col(4)).norm(), 1e-12);
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_NEAR(f.joint_axis.col(i).norm(), 1.0, 1e-12);
    EXPECT_NEAR(f.link_rotation[i].determinant(), 1.0, 1e-12);
  }
  // the wrist centre sits forearm ahead of the elbow, the palm wrist_to_palm ahead of W.
  EXPECT_NEAR((f.wrist_centre - f.elbow).norm(), arm.forearm, 1e-12);
  EXPECT_NEAR((f.palm.p - f.wrist_centre).norm(), arm.wrist_to_palm, 1e-12);
}

TEST(ArmKinematics, JacobianMatchesFiniteDifferences) {
  const ArmGeometry arm;
  std::mt19937 rng(2);
  constexpr double kH = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const ArmVector q = random_q(rng, arm);
    const ArmJacobian j = palm_jacobian(arm, q);
    for (int c = 0; c < kArmJoints; ++c) {
      ArmVector qp = q, qm = q;
      qp[c] += kH;
      qm[c] -= kH;
      const FramePose pp = palm_pose(arm, qp), pm = palm_pose(arm, qm);
      const Eigen::Vector3d v = (pp.p - pm.p) / (2 * kH);
      const Eigen::Vector3d w = rotation_difference(pm.R, pp.R) / (2 * kH);
      // central differences: O(h^2) truncation plus ~1e-16/h round-off, well under 1e-6.
      EXPECT_LT((v - j.block<3, 1>(0, c)).norm(), 1e-6) << "trial " << trial << " joint " << c;
      EXPECT_LT((w - j.block<3, 1>(3, c)).norm(), 1e-6) << "trial " << trial << " joint " << c;
    }
  }
}

TEST(ArmKinematics, PointJacobianOfPalmIsPalmJacobian) {
  const ArmGeometry arm;
  std::mt19937 rng(3);
  const ArmFrames f = arm_forward_kinematics(arm, random_q(rng, arm));
  EXPECT_TRUE(point_jacobian(f, f.palm.p).isApprox(palm_jacobian(f), 1e-14));
}

}  // namespace
}  // namespace rg
