#include "control/finger_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "support/random_joints.h"

namespace rg {
namespace {

constexpr Finger kFingers[] = {kLeft, kRight};

using rg::testing::random_q;

TEST(FingerKinematics, StraightFingerTipIsAheadOfTheBase) {
  const FingerGeometry g;
  const double length = g.abd_to_mcp + g.proximal + g.middle + g.distal;
  EXPECT_NEAR(length, 0.141, 1e-12);
  for (Finger finger : kFingers) {
    const FingerFrames f = finger_forward_kinematics(g, finger, FingerVector::Zero());
    const Eigen::Vector3d base(g.base_x, finger_side(finger) * g.base_half_spacing, 0.0);
    EXPECT_LT((f.tip - (base + Eigen::Vector3d(length, 0, 0))).norm(), 1e-12);
    // sensor frame: x forward, z towards the other finger, y = z x x (up on the left finger,
    // down on the right: the two frames are mirror images).
    EXPECT_LT((f.sensor_rotation.col(0) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
    EXPECT_LT((f.sensor_rotation.col(2) - Eigen::Vector3d(0, -finger_side(finger), 0)).norm(),
              1e-12);
    EXPECT_LT((f.sensor_rotation.col(1) - Eigen::Vector3d(0, 0, finger_side(finger))).norm(),
              1e-12);
  }
}

TEST(FingerKinematics, PositiveFlexionClosesBothFingers) {
  const FingerGeometry g;
  FingerVector q = FingerVector::Zero();
  q[kMcp] = 0.5;
  const FingerFrames left = finger_forward_kinematics(g, kLeft, q);
  const FingerFrames right = finger_forward_kinematics(g, kRight, q);
  EXPECT_LT(left.tip.y(), g.base_half_spacing);
  EXPECT_GT(right.tip.y(), -g.base_half_spacing);
  // mirror images of each other about the gripper x-z plane.
  EXPECT_NEAR(left.tip.y(), -right.tip.y(), 1e-12);
  EXPECT_NEAR(left.tip.x(), right.tip.x(), 1e-12);
  // positive abduction tilts the finger down (rotation about +y).
  q.setZero();
  q[kAbd] = 0.3;
  EXPECT_LT(finger_forward_kinematics(g, kLeft, q).tip.z(), 0.0);
  EXPECT_LT(finger_forward_kinematics(g, kRight, q).tip.z(), 0.0);
}

TEST(FingerKinematics, SensorFrameIsARotation) {
  const FingerGeometry g;
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    for (Finger finger : kFingers) {
      const FingerFrames f = finger_forward_kinematics(g, finger, random_q(rng, g));
      EXPECT_TRUE((f.sensor_rotation.transpose() * f.sensor_rotation).isIdentity(1e-12));
      EXPECT_NEAR(f.sensor_rotation.determinant(), 1.0, 1e-12);
    }
  }
}

TEST(FingerKinematics, JacobianMatchesFiniteDifferences) {
  const FingerGeometry g;
  std::mt19937 rng(5);
  constexpr double kH = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    for (Finger finger : kFingers) {
      const FingerVector q = random_q(rng, g);
      const FingerJacobian j = fingertip_jacobian(g, finger, q);
      for (int c = 0; c < kFingerJointsPerFinger; ++c) {
        FingerVector qp = q, qm = q;
        qp[c] += kH;
        qm[c] -= kH;
        const Eigen::Vector3d fd = (finger_forward_kinematics(g, finger, qp).tip -
                                    finger_forward_kinematics(g, finger, qm).tip) /
                                   (2 * kH);
        EXPECT_LT((fd - j.col(c)).norm(), 1e-8) << "finger " << finger << " joint " << c;
      }
    }
  }
}

TEST(FingerKinematics, FingertipAngleIsRightAngleWhenStraightAndDropsWhenClosing) {
  const FingerGeometry g;
  for (Finger finger : kFingers) {
    EXPECT_NEAR(fingertip_angle(g, finger, FingerVector::Zero()), std::numbers::pi / 2, 1e-12);
    double previous = std::numbers::pi / 2;
    for (double flex = 0.1; flex <= 1.2; flex += 0.1) {
      const FingerVector q(0.0, flex, flex, flex);
      const double angle = fingertip_angle(g, finger, q);
      EXPECT_LT(angle, previous) << "flexion " << flex;
      previous = angle;
    }
    // abduction alone keeps the tip straight ahead in the x-y plane.
    EXPECT_NEAR(fingertip_angle(g, finger, FingerVector(0.4, 0, 0, 0)), std::numbers::pi / 2,
                1e-12);
    // opening outward reads more than pi/2.
    EXPECT_GT(fingertip_angle(g, finger, FingerVector(0, -0.3, 0, 0)), std::numbers::pi / 2);
  }
}

TEST(FingerKinematics, FingertipAngleOfAQuarterTurn) {
  // MCP flexed by pi/2 with the rest straight: the tip lies inward of the MCP joint, so the angle
  // is atan2(abd_to_mcp, proximal + middle + distal).
  FingerGeometry g;
  g.q_max[kMcp] = 2.0;
  const FingerVector q(0, std::numbers::pi / 2, 0, 0);
  const double expected = std::atan2(g.abd_to_mcp, g.proximal + g.middle + g.distal);
  EXPECT_NEAR(fingertip_angle(g, kLeft, q), expected, 1e-12);
  EXPECT_NEAR(fingertip_angle(g, kRight, q), expected, 1e-12);
}

TEST(FingerKinematics, ContactConventions) {
  const FingerGeometry g;
  std::mt19937 rng(6);
  for (Finger finger : kFingers) {
    const FingerFrames f = finger_forward_kinematics(g, finger, random_q(rng, g));
    // theta = phi = 0: the inward face, centre + r z_f.
    EXPECT_LT(
        (contact_point(g, f, 0, 0) - (f.tip + g.tip_radius * f.sensor_rotation.col(2))).norm(),
        1e-15);
    // theta = pi/2: straight ahead along x_f; phi = pi/2: along y_f.
    EXPECT_LT((contact_point(g, f, std::numbers::pi / 2, 0) -
               (f.tip + g.tip_radius * f.sensor_rotation.col(0)))
                  .norm(),
              1e-15);
    EXPECT_LT((contact_point(g, f, 0, std::numbers::pi / 2) -
               (f.tip + g.tip_radius * f.sensor_rotation.col(1)))
                  .norm(),
              1e-15);
  }
  for (int trial = 0; trial < 100; ++trial) {
    const double theta = std::uniform_real_distribution<double>(-3.1, 3.1)(rng);
    const double phi = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
    const Eigen::Vector3d n = contact_direction(theta, phi);
    EXPECT_NEAR(n.norm(), 1.0, 1e-14);
    const ContactAngles a = contact_angles(n);
    EXPECT_NEAR(a.theta, theta, 1e-12);
    EXPECT_NEAR(a.phi, phi, 1e-12);
    // the contact frame: a rotation with z = n, x along dn/dtheta, y along dn/dphi.
    const Eigen::Matrix3d r = contact_frame(theta, phi);
    EXPECT_TRUE((r.transpose() * r).isIdentity(1e-12));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_LT((r.col(2) - n).norm(), 1e-14);
    constexpr double kH = 1e-6;
    const Eigen::Vector3d dtheta =
        (contact_direction(theta + kH, phi) - contact_direction(theta - kH, phi)) / (2 * kH);
    const Eigen::Vector3d dphi =
        (contact_direction(theta, phi + kH) - contact_direction(theta, phi - kH)) / (2 * kH);
    EXPECT_LT((r.col(0) - dtheta.normalized()).norm(), 1e-8);
    EXPECT_LT((r.col(1) - dphi.normalized()).norm(), 1e-8);
  }
}

TEST(FingerKinematics, FingerJointsSplitsTheStateVector) {
  const std::array<double, kFingerJoints> q = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(finger_joints(q, kLeft), FingerVector(1, 2, 3, 4));
  EXPECT_EQ(finger_joints(q, kRight), FingerVector(5, 6, 7, 8));
}

}  // namespace
}  // namespace rg
