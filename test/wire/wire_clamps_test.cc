// Every command field the encoders saturate at its wire range is counted, once per field per
// call, under its kind; a field inside its range (or exactly at an end) is not.

#include "wire/wire_clamps.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/lab_drives.h"
#include "wire/can_config.h"
#include "wire/gripper_codec.h"
#include "wire/mit_motor_codec.h"

namespace rg::hw {
namespace {

CanConfig lab_config() {
  const Scenario lab = rg::testing::with_lab_drives(Scenario{});
  return default_can_config(lab.hw, lab.rates.controller_hz, lab.sensors.contact_force_floor);
}

// What the board decodes from our command frames.
GripperCommand board_decodes(const JointCommand& c, const CanConfig& config) {
  GripperCommand g, got{};
  for (int i = 0; i < kFingerJoints; ++i) g[i] = c.finger[i];
  const GripperConfig& gc = config.gripper;
  JointTarget wrist;
  DecodeStats stats;
  for (const CanFrame& f : encode_gripper_command(gc.ids, g, JointTarget{}, gc.ranges)) {
    BoardFrameKind kind;
    BoardMode mode;
    EXPECT_EQ(decode_board_frame(f, gc.ids, gc.ranges, kind, mode, got, wrist, stats),
              DecodeResult::kOk);
  }
  return got;
}

TEST(WireClamps, AFingerTorquePastItsFieldCountsOncePerClampedFieldPerTick) {
  const CanConfig config = lab_config();
  JointCommand c;  // all zero: every field inside its range or at its lower end
  // the closing reflex's ~2.8 N m feed-forward on both MCPs; the field carries +-72 / 50 N m
  c.finger[kLeft * kFingerJointsPerFinger + kMcp].tau_ff = 2.8;
  c.finger[kRight * kFingerJointsPerFinger + kMcp].tau_ff = -2.8;
  const ClampCounts one = count_wire_clamps(c, config);
  EXPECT_EQ(one[ClampKind::kFingerTorque], 2u);
  EXPECT_EQ(one.total(), 2u);
  ClampCounts ticks;
  for (int tick = 0; tick < 3; ++tick) ticks += count_wire_clamps(c, config);
  EXPECT_EQ(ticks[ClampKind::kFingerTorque], 6u);
  EXPECT_EQ(ticks.total(), 6u);
  // and the board does get the field's ends: codes 4095 and 0, 72 / 50 N m
  const GripperCommand got = board_decodes(c, config);
  EXPECT_DOUBLE_EQ(got[kLeft * kFingerJointsPerFinger + kMcp].tau_ff, 1.44);
  EXPECT_DOUBLE_EQ(got[kRight * kFingerJointsPerFinger + kMcp].tau_ff, -1.44);
}

TEST(WireClamps, InsideTheRangeOrExactlyAtItsEndsNothingIsCounted) {
  const CanConfig config = lab_config();
  JointCommand c;
  c.finger[kMcp].tau_ff = 1.43;
  c.finger[kPip].tau_ff = -1.44;  // the field's lower end: carried exactly, not clamped
  c.finger[kDip].kp = 10.0;       // 500 / KP_SCALE
  c.finger[kAbd].kd = 0.2;        // 10 / KD_SCALE
  const MotorRanges& r = config.motors[0].ranges;  // transmission 1: joint = drive units
  c.arm[0] = {r.p.max, r.v.min, r.kp.max, r.kd.max, r.t.max};
  c.arm[1] = {0.3, 1.0, 100.0, 2.0, 10.0};
  const ClampCounts n = count_wire_clamps(c, config);
  EXPECT_EQ(n.total(), 0u) << clamp_counts_text(n);
  const GripperCommand got = board_decodes(c, config);
  EXPECT_NEAR(got[kMcp].tau_ff, 1.43, 144.0 / 50 / 4095);  // within one code
}

TEST(WireClamps, EachFieldCountsUnderItsKindInTheDrivesUnits) {
  CanConfig config = lab_config();
  const MotorRanges& r = config.motors[0].ranges;  // lab drives: kd 0..12, t +-21.84 N m
  JointCommand c;
  // p, v past 12.5, 65; kp, kd, t past their tops
  c.arm[0] = {13.0, 70.0, 600.0, r.kd.max + 1.0, r.t.max + 3.0};
  c.arm[1] = {0.0, 0.0, -1.0, 1.0, 0.0};        // a negative kp: below the field
  c.finger[kAbd] = {0.0, 0.0, 11.0, 0.3, 0.0};  // kp past 10, kd past 0.2 N m s/rad
  ClampCounts n = count_wire_clamps(c, config);
  EXPECT_EQ(n[ClampKind::kPositionVelocity], 2u);
  EXPECT_EQ(n[ClampKind::kArmGain], 3u);
  EXPECT_EQ(n[ClampKind::kArmTorque], 1u);
  EXPECT_EQ(n[ClampKind::kFingerGain], 2u);
  EXPECT_EQ(n[ClampKind::kFingerTorque], 0u);
  EXPECT_EQ(clamp_counts_text(n), "arm_tau 1, arm_gain 3, finger_gain 2, pos_vel 2");
  // what the drive decodes of j1: each counted field at its range end
  MotorFrameKind kind;
  MotorCommand got;
  DecodeStats stats;
  ASSERT_EQ(
      decode_motor_frame(encode_motor_command(1, joint_to_motor(c.arm[0], config.motors[0]), r), 1,
                         r, kind, got, stats),
      DecodeResult::kOk);
  EXPECT_DOUBLE_EQ(got.p, r.p.max);
  EXPECT_DOUBLE_EQ(got.v, r.v.max);
  EXPECT_DOUBLE_EQ(got.kp, r.kp.max);
  EXPECT_DOUBLE_EQ(got.kd, r.kd.max);
  EXPECT_NEAR(got.t, r.t.max, 1e-9);
  // a 2:1 transmission: the shaft sees a quarter of the joint's kd and half its torque, so
  // values past the fields in joint units fit them in the drive's
  config.motors[0].transmission = 2.0;
  c.arm[0] = {0.0, 0.0, 0.0, 4.0 * r.kd.max - 1.0, 2.0 * r.t.max - 1.0};
  n = count_wire_clamps(c, config);
  EXPECT_EQ(n[ClampKind::kArmGain], 1u);  // j2's negative kp only
  EXPECT_EQ(n[ClampKind::kArmTorque], 0u);
}

}  // namespace
}  // namespace rg::hw
