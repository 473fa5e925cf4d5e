// The controller's own kinematic model (src/control, from platform_geometry.h) against the MJCF
// as MuJoCo compiles it: the same palm and fingertip poses over random configurations.

#include <gtest/gtest.h>

#include <random>

#include "control/arm_kinematics.h"
#include "control/finger_kinematics.h"
#include "control/gravity_compensation.h"
#include "sim/platform_map.h"
#include "sim/scene_builder.h"

namespace rg {
namespace {

TEST(KinematicsVsModel, PalmAndFingertipPosesAgree) {
  const PlatformGeometry g;
  ModelPtr m = build_model("models/scenes/table.xml", {}, 0.001);
  const PlatformMap map = map_platform(m.get(), "table.xml");
  DataPtr d(mj_makeData(m.get()));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    ArmVector q;
    for (int i = 0; i < kArmJoints; ++i) {
      q[i] = g.arm.q_min[i] + u(rng) * (g.arm.q_max[i] - g.arm.q_min[i]);
      d->qpos[map.arm_qpos[i]] = q[i];
    }
    std::array<double, kFingerJoints> fq{};
    for (int i = 0; i < kFingerJoints; ++i) {
      const int j = i % kFingerJointsPerFinger;
      fq[i] = g.finger.q_min[j] + u(rng) * (g.finger.q_max[j] - g.finger.q_min[j]);
      d->qpos[map.finger_qpos[i]] = fq[i];
    }
    mj_kinematics(m.get(), d.get());
    const FramePose palm = palm_pose(g.arm, q);
    const Eigen::Vector3d palm_mj(d->site_xpos + 3 * map.palm_site);
    Eigen::Matrix3d palm_R_mj;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) palm_R_mj(r, c) = d->site_xmat[9 * map.palm_site + 3 * r + c];
    EXPECT_LT((palm.p - palm_mj).norm(), 1e-9);
    EXPECT_LT((palm.R - palm_R_mj).norm(), 1e-9);
    for (Finger f : {kLeft, kRight}) {
      const FingerFrames ff = finger_forward_kinematics(g.finger, f, finger_joints(fq, f));
      const Eigen::Vector3d tip_world = palm.p + palm.R * ff.tip;
      const Eigen::Vector3d tip_mj(d->site_xpos + 3 * map.tip_site[f]);
      EXPECT_LT((tip_world - tip_mj).norm(), 1e-9);
      Eigen::Matrix3d sensor_mj;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) sensor_mj(r, c) = d->site_xmat[9 * map.tip_site[f] + 3 * r + c];
      EXPECT_LT((palm.R * ff.sensor_rotation - sensor_mj).norm(), 1e-9);
    }
  }
}

TEST(KinematicsVsModel, GravityCompensationMatchesMujocoBias) {
  // with the fingers straight (as link 7's lumped COM assumes) and at rest, qfrc_bias on the arm
  // joints is the gravity torque
  const PlatformGeometry g;
  ModelPtr m = build_model("models/scenes/table.xml", {}, 0.001);
  const PlatformMap map = map_platform(m.get(), "table.xml");
  DataPtr d(mj_makeData(m.get()));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    ArmVector q;
    for (int i = 0; i < kArmJoints; ++i) q[i] = u(rng);
    mju_zero(d->qpos, m->nq);
    for (int i = 0; i < kArmJoints; ++i) d->qpos[map.arm_qpos[i]] = q[i];
    mju_zero(d->qvel, m->nv);
    mj_forward(m.get(), d.get());
    const ArmVector tau = gravity_torques(g.arm, q);
    for (int i = 0; i < kArmJoints; ++i) {
      // 1e-4 N m: the MJCF rounds link 7's mass and COM (1.07716 kg at 0.0742745 m) so its subtree
      // lands on 0.085
      EXPECT_NEAR(tau[i], d->qfrc_bias[map.arm_dof[i]], 1e-4) << "joint " << i;
    }
  }
}

}  // namespace
}  // namespace rg
