// Commands are clamped to the platform's joint limits and to what the wire can carry; anything
// not finite is refused.

#include "hw/command_limiter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rg::hw {
namespace {

class CommandLimiterTest : public ::testing::Test {
 protected:
  PlatformGeometry g_;
  Scenario s_;
  CanConfig config_ =
      default_can_config(s_.hw, s_.rates.controller_hz, s_.sensors.contact_force_floor);
  CommandLimiter limiter_{g_, config_};
};

TEST_F(CommandLimiterTest, InsideTheLimitsNothingChanges) {
  JointCommand c;
  c.arm[1] = {0.5, 1.0, 100.0, 2.0, 5.0};
  c.finger[kMcp] = {0.9, 0.5, 2.5, 0.05, 0.1};
  const JointCommand before = c;
  const LimitResult r = limiter_.apply(c);
  EXPECT_EQ(r.non_finite, -1);
  EXPECT_EQ(r.clamped, 0);
  EXPECT_EQ(c.arm[1].q_des, before.arm[1].q_des);
  EXPECT_EQ(c.finger[kMcp].kp, before.finger[kMcp].kp);
}

TEST_F(CommandLimiterTest, LimitViolationsAreClampedPerField) {
  JointCommand c;
  c.arm[0] = {10.0, -100.0, 1e4, 50.0, -1e3};  // every field beyond its limit
  c.arm[3] = {-3.0, 0.0, -5.0, -1.0, 0.0};     // below q_min, negative gains
  c.finger[kLeft * 4 + kAbd] = {2.0, 0.0, 50.0, 0.0, 20.0};
  const LimitResult r = limiter_.apply(c);
  EXPECT_EQ(r.non_finite, -1);
  EXPECT_EQ(c.arm[0].q_des, g_.arm.q_max[0]);
  EXPECT_EQ(c.arm[0].qd_des, -g_.arm.qd_max[0]);
  EXPECT_EQ(c.arm[0].kp, 500.0);                            // the MIT KP field's top
  EXPECT_EQ(c.arm[0].kd, config_.motors[0].ranges.kd.max);  // the drive's KD field top
  // j1 is rated 36 N m but the drive's T field tops out at 18 N m (transmission 1)
  EXPECT_EQ(c.arm[0].tau_ff, -18.0);
  EXPECT_EQ(c.arm[3].q_des, g_.arm.q_min[3]);
  EXPECT_EQ(c.arm[3].kp, 0.0);
  EXPECT_EQ(c.arm[3].kd, 0.0);
  EXPECT_EQ(c.finger[kAbd].q_des, g_.finger.q_max[kAbd]);
  EXPECT_EQ(c.finger[kAbd].kp, config_.gripper.ranges.kp.max);
  // the XM430 is rated 4.1 N m but the board's torque field carries 72 / 50 N m (eb563df's
  // T_MAX and its x50 torque scale, hw/README.md)
  EXPECT_LT(72.0 / 50.0, g_.finger.motor_tau_max);
  EXPECT_DOUBLE_EQ(c.finger[kAbd].tau_ff, 72.0 / 50.0);
  EXPECT_EQ(r.clamped, 5 + 3 + 3);
  EXPECT_EQ(r.clamped_by_joint[0], 5);
  EXPECT_EQ(r.clamped_by_joint[kArmJoints], 3);
  // the same 11 fields by kind: j1 q, qd, j4 q and the abduction's q; j1 kp, kd and j4 kp, kd
  EXPECT_EQ(r.by_kind[ClampKind::kPositionVelocity], 4u);
  EXPECT_EQ(r.by_kind[ClampKind::kArmGain], 4u);
  EXPECT_EQ(r.by_kind[ClampKind::kArmTorque], 1u);
  EXPECT_EQ(r.by_kind[ClampKind::kFingerGain], 1u);
  EXPECT_EQ(r.by_kind[ClampKind::kFingerTorque], 1u);
  EXPECT_EQ(r.by_kind.total(), 11u);
}

TEST_F(CommandLimiterTest, TransmissionScalesWhatTheWireCarries) {
  CanConfig geared = config_;
  geared.motors[0].transmission = 2.0;  // a 2:1 belt: twice the torque, four times the gains
  const CommandLimiter limiter(g_, geared);
  EXPECT_EQ(limiter.limits(0).tau.max, 36.0);
  EXPECT_EQ(limiter.limits(0).kd.max, 4.0 * config_.motors[0].ranges.kd.max);
}

TEST_F(CommandLimiterTest, NonFiniteFieldsAreRefusedAndNamed) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    JointCommand c;
    c.finger[5].kd = bad;  // right finger MCP
    EXPECT_EQ(limiter_.apply(c).non_finite, kArmJoints + 5);
    EXPECT_STREQ(command_joint_name(kArmJoints + 5), "right finger MCP");
    JointCommand d;
    d.arm[2].q_des = -bad;
    EXPECT_EQ(limiter_.apply(d).non_finite, 2);
  }
}

}  // namespace
}  // namespace rg::hw
