// The gripper board's CAN FD frames (MIT-ICL_DXL_Board eb563df, hw/README.md): round trips over
// every range, the board's slot order against ours, the ToF mapping to eq. (2)'s channels, and
// rejection of malformed frames. Hand-worked bytes are in firmware_bytes_test.cc.

#include "wire/gripper_codec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "support/codec_steps.h"
#include "wire/mit_motor_codec.h"

namespace rg::hw {
namespace {

constexpr double kEps = 1e-9;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

using rg::testing::expect_within_float_step;
using rg::testing::expect_within_step;

TEST(GripperCodec, CommandRoundTripWithinOneStepOverEachRange) {
  const GripperRanges r;
  const BoardIds ids;
  DecodeStats stats;
  for (int k = 0; k <= 2000; ++k) {
    GripperCommand c;
    auto target = [&](double shift) {
      // each joint a different phase of the sweep, so the joints' slots cannot be swapped
      const double a = std::fmod(k / 2000.0 + shift, 1.0000001);
      auto lerp = [a](Range rg) { return rg.min + a * (rg.max - rg.min); };
      return JointTarget{lerp(r.p), lerp(r.v), lerp(r.kp), lerp(r.kd), lerp(r.t)};
    };
    for (int j = 0; j < kFingerJoints; ++j) c[j] = target(j * 0.125);
    const JointTarget wrist = target(0.0625);
    const auto frames = encode_gripper_command(ids, c, wrist, r);
    GripperCommand back{};
    JointTarget back_wrist;
    for (const CanFrame& f : frames) {
      ASSERT_TRUE(f.fd());
      ASSERT_EQ(f.len, kBoardFrameBytes);
      BoardFrameKind kind;
      BoardMode mode;
      ASSERT_EQ(decode_board_frame(f, ids, r, kind, mode, back, back_wrist, stats),
                DecodeResult::kOk);
      EXPECT_EQ(kind, f.id == ids.left_command ? BoardFrameKind::kLeftCommand
                                               : BoardFrameKind::kRightCommand);
    }
    std::vector<std::pair<JointTarget, JointTarget>> pairs;
    for (int j = 0; j < kFingerJoints; ++j) pairs.push_back({c[j], back[j]});
    pairs.push_back({wrist, back_wrist});
    for (const auto& [want, got] : pairs) {
      expect_within_step(want.q_des, got.q_des, r.p, kPositionBits, kEps);
      expect_within_step(want.qd_des, got.qd_des, r.v, kFieldBits, kEps);
      // gains and torque travel times the board's scale of 50: steps of 500/4095/50 etc.
      expect_within_step(want.kp, got.kp, r.kp, kFieldBits, kEps);
      expect_within_step(want.kd, got.kd, r.kd, kFieldBits, kEps);
      expect_within_step(want.tau_ff, got.tau_ff, r.t, kFieldBits, kEps);
    }
  }
  EXPECT_EQ(stats.accepted, 2u * 2001u);
}

TEST(GripperCodec, BoardSlotOrderAgainstOurs) {
  // the board: id 3 = left MCP, PIP, DIP, abd; id 4 = right MCP, PIP, DIP, abd, wrist roll.
  // ours: [abd, MCP, PIP, DIP] per finger, left first. Tag each joint by its q_des.
  const GripperRanges r;
  GripperCommand c;
  for (int j = 0; j < kFingerJoints; ++j) c[j] = {0.5 * (j + 1), 0, 0, 0, 0};
  const auto f = encode_gripper_command(BoardIds{}, c, JointTarget{-3.0, 0, 0, 0, 0}, r);
  auto slot_q = [&](const CanFrame& fr, int k) {
    return uint_to_float((fr.data[8 * k] << 8) | fr.data[8 * k + 1], r.p, kPositionBits);
  };
  const int left_slot_joint[4] = {1, 2, 3, 0};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(slot_q(f[0], k), c[left_slot_joint[k]].q_des, quantum(r.p, 16)) << k;
    EXPECT_NEAR(slot_q(f[1], k), c[4 + left_slot_joint[k]].q_des, quantum(r.p, 16)) << k;
  }
  EXPECT_NEAR(slot_q(f[1], 4), -3.0, quantum(r.p, 16));
  // joint state (dxl_control.cpp): L MCP PIP DIP, R MCP PIP DIP, L abd, R abd, wrist
  GripperJoints s;
  for (int j = 0; j < kFingerJoints; ++j) s.q[j] = 0.5 * (j + 1);
  s.wrist_q = -3.0;
  const CanFrame st = encode_gripper_joints(BoardIds{}, s, r);
  const int state_joint[8] = {1, 2, 3, 5, 6, 7, 0, 4};
  for (int k = 0; k < 8; ++k) {
    const double q = uint_to_float((st.data[5 * k] << 8) | st.data[5 * k + 1], r.p, 16);
    EXPECT_NEAR(q, s.q[state_joint[k]], quantum(r.p, 16)) << k;
  }
  EXPECT_NEAR(uint_to_float((st.data[40] << 8) | st.data[41], r.p, 16), -3.0, quantum(r.p, 16));
}

TEST(GripperCodec, JointStateRoundTripWithinOneStepOverEachRange) {
  const GripperRanges r;
  DecodeStats stats;
  for (int k = 0; k <= 2000; ++k) {
    const double a = k / 2000.0;
    auto lerp = [a](Range rg, double shift) {
      return rg.min + std::fmod(a + shift, 1.0) * (rg.max - rg.min);
    };
    GripperJoints s;
    for (int j = 0; j < kFingerJoints; ++j) {
      s.q[j] = lerp(r.p, 0.1 * j);
      s.qd[j] = lerp(r.v, 0.05 * j);
      s.tau[j] = lerp(r.t, 0.07 * j);
    }
    s.wrist_q = lerp(r.p, 0.9);
    s.wrist_qd = lerp(r.v, 0.45);
    s.wrist_tau = lerp(r.t, 0.63);
    GripperJoints back;
    ASSERT_EQ(
        decode_gripper_joints(encode_gripper_joints(BoardIds{}, s, r), BoardIds{}, r, back, stats),
        DecodeResult::kOk);
    for (int j = 0; j < kFingerJoints; ++j) {
      expect_within_float_step(s.q[j], back.q[j], r.p, 16);
      expect_within_float_step(s.qd[j], back.qd[j], r.v, 12);
      expect_within_float_step(s.tau[j], back.tau[j], r.t, 12);
    }
    expect_within_float_step(s.wrist_q, back.wrist_q, r.p, 16);
    expect_within_float_step(s.wrist_qd, back.wrist_qd, r.v, 12);
    expect_within_float_step(s.wrist_tau, back.wrist_tau, r.t, 12);
  }
}

TEST(GripperCodec, SensorsRoundTripAndClampLikeTheBoard) {
  const GripperRanges r;
  DecodeStats stats;
  for (int k = 0; k <= 2000; ++k) {
    const double a = k / 2000.0;
    auto lerp = [a](Range rg, double shift) {
      return rg.min + std::fmod(a + shift, 1.0) * (rg.max - rg.min);
    };
    GripperSensors s;
    for (int t = 0; t < 2; ++t) {
      s.tip[t].force = {lerp(r.force_t, 0.1 + t), lerp(r.force_t, 0.3 + t),
                        lerp(r.force_n, 0.7 + t)};
      s.tip[t].theta = lerp(r.angle, 0.2 * t) * kDeg;
      s.tip[t].phi = lerp(r.angle, 0.4 + 0.2 * t) * kDeg;
      for (int i = 0; i < 5; ++i) s.tof[t][i] = static_cast<std::uint8_t>((k + 37 * i + t) % 256);
    }
    s.palm_tof = static_cast<std::uint8_t>(k % 256);
    GripperSensors back;
    ASSERT_EQ(decode_gripper_sensors(encode_gripper_sensors(BoardIds{}, s, r), BoardIds{}, r, back,
                                     stats),
              DecodeResult::kOk);
    for (int t = 0; t < 2; ++t) {
      expect_within_float_step(s.tip[t].force[0], back.tip[t].force[0], r.force_t, 12);
      expect_within_float_step(s.tip[t].force[1], back.tip[t].force[1], r.force_t, 12);
      expect_within_float_step(s.tip[t].force[2], back.tip[t].force[2], r.force_n, 12);
      expect_within_float_step(s.tip[t].theta, back.tip[t].theta, r.angle, 12, kDeg);
      expect_within_float_step(s.tip[t].phi, back.tip[t].phi, r.angle, 12, kDeg);
      EXPECT_EQ(back.tof[t], s.tof[t]);
    }
    EXPECT_EQ(back.palm_tof, s.palm_tof);
  }
  // beyond the ranges the board clamps (pack_reply48_sens): no wrap into the next field
  GripperSensors s;
  s.tip[0].force = {100.0, -100.0, 100.0};
  s.tip[0].theta = 90.0 * kDeg;
  s.tip[0].phi = -180.0 * kDeg;
  GripperSensors back;
  ASSERT_EQ(
      decode_gripper_sensors(encode_gripper_sensors(BoardIds{}, s, r), BoardIds{}, r, back, stats),
      DecodeResult::kOk);
  EXPECT_NEAR(back.tip[0].force[0], r.force_t.max, 1e-5);
  EXPECT_NEAR(back.tip[0].force[1], r.force_t.min, 1e-9);
  EXPECT_NEAR(back.tip[0].force[2], r.force_n.max, 1e-5);
  EXPECT_NEAR(back.tip[0].theta, r.angle.max * kDeg, 1e-6);
  EXPECT_NEAR(back.tip[0].phi, r.angle.min * kDeg, 1e-9);
}

TEST(GripperCodec, TofPairsMapToTheThreeDirectionsAsTheDemo) {
  const GripperRanges r;
  SensorFrame out;
  GripperSensors s;
  // right finger: forward pair (raw 0, 2) one valid, inward pair (1, 3) none, outward raw 4
  s.tof[1] = {0, 0, 80, 250, 30};
  s.palm_tof = 120;
  apply_gripper_sensors(s, r, 0.05, out);
  EXPECT_TRUE(out.proximity_valid[kFwdR]);
  EXPECT_NEAR(out.proximity[kFwdR], 0.080, 1e-12);  // the one that is a reading
  EXPECT_FALSE(out.proximity_valid[kInR]);          // 0 = no reading, 250 > 200 mm range
  EXPECT_NEAR(out.proximity[kInR], 0.200, 1e-12);
  EXPECT_TRUE(out.proximity_valid[kOutR]);
  EXPECT_NEAR(out.proximity[kOutR], 0.030, 1e-12);
  EXPECT_TRUE(out.proximity_valid[kPalm]);
  EXPECT_NEAR(out.proximity[kPalm], 0.120, 1e-12);
  // contact is fz above the floor (the board sends no flag)
  s.tip[0].force = {0, 0, 0.06};
  apply_gripper_sensors(s, r, 0.05, out);
  EXPECT_TRUE(out.tip[0].in_contact);
  EXPECT_FALSE(out.tip[1].in_contact);
  // the emulator's direction: each channel twice in its pair, a miss as 255
  SensorFrame f;
  f.proximity.fill(0.1);
  f.proximity_valid.fill(true);
  f.proximity_valid[kInL] = false;
  f.proximity[kFwdL] = 0.0424;
  const GripperSensors raw = gripper_sensors_of(f);
  EXPECT_EQ(raw.tof[0][0], 42);
  EXPECT_EQ(raw.tof[0][2], 42);
  EXPECT_EQ(raw.tof[0][1], 255);
  EXPECT_EQ(raw.tof[0][3], 255);
  EXPECT_EQ(raw.tof[0][4], 100);
  SensorFrame again;
  apply_gripper_sensors(raw, r, 0.05, again);
  EXPECT_NEAR(again.proximity[kFwdL], 0.042, 1e-12);
  EXPECT_FALSE(again.proximity_valid[kInL]);
  EXPECT_NEAR(again.proximity[kOutR], 0.100, 1e-12);
}

TEST(GripperCodec, MalformedFramesAreRejectedAndCounted) {
  const GripperRanges r;
  const BoardIds ids;
  DecodeStats stats;
  GripperJoints joints;
  const CanFrame state = encode_gripper_joints(ids, joints, r);
  BoardIds other;
  other.joint_state = 9;
  EXPECT_EQ(decode_gripper_joints(state, other, r, joints, stats), DecodeResult::kWrongId);
  CanFrame shorter = state;
  shorter.len = 32;  // 9 joints x 5 bytes need 45
  EXPECT_EQ(decode_gripper_joints(shorter, ids, r, joints, stats), DecodeResult::kWrongLength);
  CanFrame classic = state;
  classic.flags = 0;
  classic.len = 8;
  EXPECT_EQ(decode_gripper_joints(classic, ids, r, joints, stats), DecodeResult::kWrongLength);
  CanFrame extended = state;
  extended.flags |= CanFrame::kExtended;
  EXPECT_EQ(decode_gripper_joints(extended, ids, r, joints, stats), DecodeResult::kWrongId);

  GripperSensors sensors;
  CanFrame sens = encode_gripper_sensors(ids, sensors, r);
  sens.len = 24;  // the palm ToF is byte 26
  EXPECT_EQ(decode_gripper_sensors(sens, ids, r, sensors, stats), DecodeResult::kWrongLength);

  BoardFrameKind kind;
  BoardMode mode;
  GripperCommand c{};
  JointTarget wrist;
  CanFrame m = encode_board_mode(ids, BoardMode::kCurrentControl);
  m.data[7] = 0xFA;  // disable exists only in later versions of the board
  EXPECT_EQ(decode_board_frame(m, ids, r, kind, mode, c, wrist, stats), DecodeResult::kOutOfRange);
  CanFrame right = encode_gripper_command(ids, c, wrist, r)[1];
  right.len = 32;  // the wrist slot is bytes 32..39
  EXPECT_EQ(decode_board_frame(right, ids, r, kind, mode, c, wrist, stats),
            DecodeResult::kWrongLength);
  CanFrame stray = right;
  stray.id = ids.joint_state;  // the board's own output is not a command
  EXPECT_EQ(decode_board_frame(stray, ids, r, kind, mode, c, wrist, stats), DecodeResult::kWrongId);

  EXPECT_EQ(stats.wrong_id, 3u);
  EXPECT_EQ(stats.wrong_length, 4u);
  EXPECT_EQ(stats.out_of_range, 1u);
  EXPECT_EQ(stats.accepted, 0u);
}

}  // namespace
}  // namespace rg::hw
