// The gripper board's CAN FD frames against the layout in hw/README.md.

#include "hw/gripper_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rg::hw {
namespace {

constexpr double kEps = 1e-9;

void expect_within_step(double x, double back, Range r, int bits) {
  EXPECT_LE(back, x + kEps) << x;
  EXPECT_GT(back, x - quantum(r, bits) - kEps) << x;
}

TEST(GripperCodec, CommandRoundTripWithinOneStepOverEachRange) {
  const GripperRanges r;
  DecodeStats stats;
  for (int k = 0; k <= 2000; ++k) {
    GripperCommand c;
    for (int j = 0; j < kFingerJoints; ++j) {
      // each joint a different phase of the sweep, so the joints' slots cannot be swapped
      const double a = std::fmod(k / 2000.0 + j * 0.125, 1.0000001);
      auto lerp = [a](Range rg) { return rg.min + a * (rg.max - rg.min); };
      c[j] = {lerp(r.p), lerp(r.v), lerp(r.kp), lerp(r.kd), lerp(r.t)};
    }
    const CanFrame f = encode_gripper_command(0x20, c, r);
    ASSERT_TRUE(f.fd());
    ASSERT_EQ(f.len, 64);
    GripperFrameKind kind;
    GripperCommand back;
    ASSERT_EQ(decode_gripper_frame(f, 0x20, r, kind, back, stats), DecodeResult::kOk);
    ASSERT_EQ(kind, GripperFrameKind::kCommand);
    for (int j = 0; j < kFingerJoints; ++j) {
      expect_within_step(c[j].q_des, back[j].q_des, r.p, 16);
      expect_within_step(c[j].qd_des, back[j].qd_des, r.v, 12);
      expect_within_step(c[j].kp, back[j].kp, r.kp, 12);
      expect_within_step(c[j].kd, back[j].kd, r.kd, 12);
      expect_within_step(c[j].tau_ff, back[j].tau_ff, r.t, 12);
    }
  }
}

TEST(GripperCodec, StateRoundTripWithinOneStepOverEachRange) {
  const GripperRanges r;
  DecodeStats stats;
  for (int k = 0; k <= 2000; ++k) {
    const double a = k / 2000.0;
    auto lerp = [a](Range rg, double shift = 0.0) {
      return rg.min + std::fmod(a + shift, 1.0) * (rg.max - rg.min);
    };
    GripperState s;
    s.sequence = static_cast<std::uint8_t>(k);
    s.enabled = k % 2;
    for (int j = 0; j < kFingerJoints; ++j) {
      s.q[j] = lerp(r.p, 0.1 * j);
      s.qd[j] = lerp(r.v, 0.05 * j);
      s.tau[j] = lerp(r.t, 0.07 * j);
    }
    for (int t = 0; t < 2; ++t) {
      s.tip[t].force = {lerp(r.force, 0.1 + t), lerp(r.force, 0.3 + t), lerp(r.force, 0.7 + t)};
      s.tip[t].theta = lerp(r.theta, 0.2 * t);
      s.tip[t].phi = lerp(r.phi, 0.4 * t);
      s.tip[t].in_contact = (k + t) % 3 == 0;
      s.tip_valid[t] = (k + t) % 5 != 0;
    }
    for (int i = 0; i < kNumProximity; ++i) {
      s.proximity[i] = 0.2 * std::fmod(a + 0.1 * i, 1.0);
      s.proximity_valid[i] = (k + i) % 7 != 0;
    }
    GripperState back;
    ASSERT_EQ(decode_gripper_state(encode_gripper_state(0x21, s, r), 0x21, r, back, stats),
              DecodeResult::kOk);
    EXPECT_EQ(back.sequence, s.sequence);
    EXPECT_EQ(back.enabled, s.enabled);
    for (int j = 0; j < kFingerJoints; ++j) {
      expect_within_step(s.q[j], back.q[j], r.p, 16);
      expect_within_step(s.qd[j], back.qd[j], r.v, 12);
      expect_within_step(s.tau[j], back.tau[j], r.t, 12);
    }
    for (int t = 0; t < 2; ++t) {
      for (int c = 0; c < 3; ++c)
        expect_within_step(s.tip[t].force[c], back.tip[t].force[c], r.force, 12);
      expect_within_step(s.tip[t].theta, back.tip[t].theta, r.theta, 12);
      expect_within_step(s.tip[t].phi, back.tip[t].phi, r.phi, 12);
      EXPECT_EQ(back.tip[t].in_contact, s.tip[t].in_contact);
      EXPECT_EQ(back.tip_valid[t], s.tip_valid[t]);
    }
    for (int i = 0; i < kNumProximity; ++i) {
      EXPECT_EQ(back.proximity_valid[i], s.proximity_valid[i]);
      // whole millimetres, rounded; no reading decodes to max range
      const double want = s.proximity_valid[i] ? s.proximity[i] : 0.2;
      EXPECT_NEAR(back.proximity[i], want, 0.5e-3 + kEps);
    }
  }
}

TEST(GripperCodec, StateBytesFollowTheLayout) {
  const GripperRanges r;
  GripperState s;
  s.sequence = 5;
  s.enabled = true;
  s.tip_valid = {true, true};
  s.tip[0].in_contact = true;
  s.proximity.fill(0.1);
  s.proximity_valid.fill(true);
  s.proximity_valid[kOutR] = false;
  const CanFrame f = encode_gripper_state(0x21, s, r);
  std::vector<std::uint8_t> want = {0x05, 0x0F};
  // joints at zero: p just below mid-scale (0x7FFF), v and tau 0x7FF
  for (int j = 0; j < kFingerJoints; ++j) {
    for (std::uint8_t b : {0x7F, 0xFF, 0x7F, 0xF7, 0xFF}) want.push_back(b);
  }
  // zero force and the nominal contact (theta = phi = 0) sit exactly on code 0x800
  for (int k = 0; k < 5; ++k) {
    for (std::uint8_t b : {0x80, 0x08, 0x00}) want.push_back(b);
  }
  for (int i = 0; i < 6; ++i) want.push_back(100);
  want.push_back(0xFF);
  ASSERT_EQ(want.size(), 64u);
  EXPECT_EQ(f.id, 0x21u);
  EXPECT_TRUE(f.fd());
  EXPECT_EQ(std::vector<std::uint8_t>(f.data.begin(), f.data.begin() + f.len), want);
  GripperState back;
  DecodeStats stats;
  ASSERT_EQ(decode_gripper_state(f, 0x21, r, back, stats), DecodeResult::kOk);
  EXPECT_EQ(back.tip[0].force[2], 0.0);
  EXPECT_EQ(back.tip[1].theta, 0.0);
}

TEST(GripperCodec, SpecialFrames) {
  const GripperRanges r;
  DecodeStats stats;
  GripperFrameKind kind;
  GripperCommand c;
  const CanFrame on = encode_gripper_special(0x20, GripperFrameKind::kEnable);
  EXPECT_EQ(on.len, 8);
  EXPECT_EQ(on.data[7], 0xFC);
  ASSERT_EQ(decode_gripper_frame(on, 0x20, r, kind, c, stats), DecodeResult::kOk);
  EXPECT_EQ(kind, GripperFrameKind::kEnable);
  const CanFrame off = encode_gripper_special(0x20, GripperFrameKind::kDisable);
  EXPECT_EQ(off.data[7], 0xFD);
  ASSERT_EQ(decode_gripper_frame(off, 0x20, r, kind, c, stats), DecodeResult::kOk);
  EXPECT_EQ(kind, GripperFrameKind::kDisable);
  // the motors' zero frame means nothing to the board
  CanFrame zero = off;
  zero.data[7] = 0xFE;
  EXPECT_EQ(decode_gripper_frame(zero, 0x20, r, kind, c, stats), DecodeResult::kOutOfRange);
}

TEST(GripperCodec, MalformedFramesAreRejectedAndCounted) {
  const GripperRanges r;
  DecodeStats stats;
  GripperState s, back;
  const CanFrame good = encode_gripper_state(0x21, s, r);
  EXPECT_EQ(decode_gripper_state(good, 0x22, r, back, stats), DecodeResult::kWrongId);
  CanFrame shorter = good;
  shorter.len = 48;
  EXPECT_EQ(decode_gripper_state(shorter, 0x21, r, back, stats), DecodeResult::kWrongLength);
  CanFrame classic = good;
  classic.flags = 0;
  classic.len = 8;
  EXPECT_EQ(decode_gripper_state(classic, 0x21, r, back, stats), DecodeResult::kWrongLength);
  CanFrame reserved = good;
  reserved.data[1] |= 0x80;
  EXPECT_EQ(decode_gripper_state(reserved, 0x21, r, back, stats), DecodeResult::kOutOfRange);
  CanFrame tof = good;
  tof.data[60] = 201;  // beyond the sensor's 200 mm and not the "no reading" code
  EXPECT_EQ(decode_gripper_state(tof, 0x21, r, back, stats), DecodeResult::kOutOfRange);

  GripperFrameKind kind;
  GripperCommand c;
  CanFrame cmd = encode_gripper_command(0x20, c, r);
  EXPECT_EQ(decode_gripper_frame(cmd, 0x21, r, kind, c, stats), DecodeResult::kWrongId);
  cmd.len = 32;
  EXPECT_EQ(decode_gripper_frame(cmd, 0x20, r, kind, c, stats), DecodeResult::kWrongLength);

  EXPECT_EQ(stats.wrong_id, 2u);
  EXPECT_EQ(stats.wrong_length, 3u);
  EXPECT_EQ(stats.out_of_range, 2u);
  EXPECT_EQ(stats.accepted, 0u);
}

}  // namespace
}  // namespace rg::hw
