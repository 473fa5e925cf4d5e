#include "control/gravity_compensation.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "support/random_joints.h"

namespace rg {
namespace {

using rg::testing::random_q;

// tau = dV/dq by central differences of the potential energy.
ArmVector numeric_gravity(const ArmGeometry& arm, const ArmVector& q, const ArmPayload& payload) {
  constexpr double kH = 1e-6;
  ArmVector tau;
  for (int j = 0; j < kArmJoints; ++j) {
    ArmVector qp = q, qm = q;
    qp[j] += kH;
    qm[j] -= kH;
    tau[j] = (arm_potential_energy(arm, qp, payload) - arm_potential_energy(arm, qm, payload)) /
             (2 * kH);
  }
  return tau;
}

TEST(GravityCompensation, EqualsTheGradientOfPotentialEnergy) {
  const ArmGeometry arm;
  std::mt19937 rng(8);
  ArmPayload payload;
  payload.mass = 0.35;
  payload.com_gripper = Eigen::Vector3d(0.08, 0.0, 0.01);
  for (int trial = 0; trial < 100; ++trial) {
    const ArmVector q = random_q(rng, arm);
    // V ~ 40 J, so round-off in the difference is ~1e-16 * 40 / 1e-6 ~ 1e-8 N m.
    EXPECT_LT((gravity_torques(arm, q) - numeric_gravity(arm, q, {})).norm(), 1e-6);
    EXPECT_LT((gravity_torques(arm, q, payload) - numeric_gravity(arm, q, payload)).norm(), 1e-6);
  }
}

TEST(GravityCompensation, HorizontalArmAtZero) {
  // arm straight out along +x: the shoulder pitch (about +y, positive tilts down) must push up,
  // i.e. a negative torque of the summed moment; nothing else is loaded.
  const ArmGeometry arm;
  const ArmVector tau = gravity_torques(arm, ArmVector::Zero());
  const double l1 = arm.upper_arm, l2 = arm.forearm;
  double moment = 0.0;
  moment += arm.link_mass[2] * arm.link_com[2][0];
  moment += arm.link_mass[3] * (l1 + arm.link_com[3][0]);
  moment += (arm.link_mass[4] + arm.link_mass[5]) * (l1 + l2);
  moment += arm.link_mass[6] * (l1 + l2 + arm.link_com[6][0]);
  EXPECT_NEAR(tau[1], -kGravityAcceleration * moment, 1e-9);
  EXPECT_NEAR(tau[0], 0.0, 1e-12);
  EXPECT_NEAR(tau[2], 0.0, 1e-12);
  EXPECT_NEAR(tau[6], 0.0, 1e-12);
  EXPECT_NEAR(tau[4], -kGravityAcceleration * arm.link_mass[6] * arm.link_com[6][0], 1e-9);
  // a hanging-down arm needs no torque.
  ArmVector down = ArmVector::Zero();
  down[1] = std::numbers::pi / 2;
  EXPECT_LT(gravity_torques(arm, down).norm(), 1e-9);
}

TEST(GravityCompensation, PayloadAddsItsWeightAtThePalm) {
  const ArmGeometry arm;
  ArmPayload payload;
  payload.mass = 0.5;
  const ArmVector extra =
      gravity_torques(arm, ArmVector::Zero(), payload) - gravity_torques(arm, ArmVector::Zero());
  const double reach = arm.upper_arm + arm.forearm + arm.wrist_to_palm;
  EXPECT_NEAR(extra[1], -kGravityAcceleration * payload.mass * reach, 1e-9);
  EXPECT_NEAR(extra[3], -kGravityAcceleration * payload.mass * (arm.forearm + arm.wrist_to_palm),
              1e-9);
}

}  // namespace
}  // namespace rg
