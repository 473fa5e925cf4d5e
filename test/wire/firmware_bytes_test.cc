// Expected bytes worked out by hand from the firmware's packing rules (hw/README.md): the MIT
// drives' can.c (pack_reply, unpack_cmd) and math_ops.c (float_to_uint truncates, no clamp), the
// gripper board's pack_can_functions.cpp / dxl_control.cpp / fdcan.h at eb563df.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "wire/can_config.h"
#include "wire/gripper_codec.h"
#include "wire/mit_motor_codec.h"

namespace rg::hw {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the first `n` data bytes (all `len` by default), as ints
std::vector<int> first_bytes(const CanFrame& f, int n = -1) {
  return std::vector<int>(f.data.begin(), f.data.begin() + (n < 0 ? f.len : n));
}

// a current drive: I_MAX 40 A, KT 0.091 N m/A, GR 6 -> torque over +-21.84 N m
MotorRanges current_drive(double kd_max = 5.0) {
  return motor_ranges(DriveFirmware::k08bfade, {40.0, 0.091, 6.0, kd_max});
}

TEST(FirmwareBytes, DriveCommandTable) {
  const MotorRanges r = current_drive();
  struct Row {
    MotorCommand c;
    std::vector<int> want;
  };
  // p: (x + 12.5) 65535 / 25; v: (x + 65) 4095 / 130; kp: x 4095 / 500; kd: x 4095 / 5;
  // t: (x + T) 4095 / 2T, T = I_MAX*KT*GR as the drive computes it in float: 21.84f =
  // 21.8400002 (src/wire/drive_firmware.cc); each truncated
  const double t_max = static_cast<double>(21.84f);
  const Row rows[] = {
      // zero: p 32767.5 -> 0x7FFF, v 2047.5 -> 0x7FF, t 2047.5 -> 0x7FF
      {{0, 0, 0, 0, 0}, {0x7F, 0xFF, 0x7F, 0xF0, 0x00, 0x00, 0x07, 0xFF}},
      // the range ends: every field at its top code / at code 0
      {{12.5, 65, 500, 5, t_max}, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}},
      {{-12.5, -65, 0, 0, -t_max}, {0, 0, 0, 0, 0, 0, 0, 0}},
      // t = 21.84 exactly is 2.4e-7 N m below the drive's T: 4094.99998 -> 4094 = 0xFFE, and with
      // every other field at its top that is FF x7 FE, the set-zero frame: the guard sends kd one
      // code lower (byte 6 EF) so the drive reads a command
      {{12.5, 65, 500, 5, 21.84}, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xEF, 0xFE}},
      // exactly on a code: kd = 2 is code 1638 (1638 * 5 / 4095 = 2), kp = 100 code 819
      // (819 * 500 / 4095 = 100); t = 10.16, on code 3000 of a +-21.84 range, is 2e-7 N m short
      // of it on the drive's float range: 2999.99998 -> 2999 = 0xBB7
      {{0, 0, 100, 2, 10.16}, {0x7F, 0xFF, 0x7F, 0xF3, 0x33, 0x66, 0x6B, 0xB7}},
      // beyond the ends: clamped on our side (the drive would not)
      {{20, -100, 900, 9, 40}, {0xFF, 0xFF, 0x00, 0x0F, 0xFF, 0xFF, 0xFF, 0xFF}},
  };
  for (const Row& row : rows) {
    const CanFrame f = encode_motor_command(3, row.c, r);
    EXPECT_EQ(f.id, 3u);
    EXPECT_EQ(first_bytes(f), row.want) << row.c.p << " " << row.c.t;
  }
}

TEST(FirmwareBytes, WidenedKdArrivesScaledOnADefaultDrive) {
  // kd = 2 sent over 0..12 is code 682 (0x2AA); a drive with KD_MAX 5 reads 682 * 5 / 4095
  const CanFrame f = encode_motor_command(1, {0, 0, 0, 2, 0}, current_drive(12.0));
  EXPECT_EQ(f.data[5], 0x2A);
  EXPECT_EQ(f.data[6] >> 4, 0xA);
  MotorFrameKind kind;
  MotorCommand got;
  DecodeStats stats;
  ASSERT_EQ(decode_motor_frame(f, 1, current_drive(5.0), kind, got, stats), DecodeResult::kOk);
  EXPECT_NEAR(got.kd, 0.8327, 1e-4);
}

TEST(FirmwareBytes, TorqueRangePerFirmwareVersion) {
  const DriveFlash flash{40.0, 0.091, 6.0, 5.0};
  EXPECT_DOUBLE_EQ(command_torque_range(DriveFirmware::k90061ee, flash).max, 18.0);
  // I_MAX*KT*GR in the firmware's float maths: 21.84f, not 21.84
  EXPECT_EQ(command_torque_range(DriveFirmware::k63b3d11, flash).max, static_cast<double>(21.84f));
  EXPECT_EQ(reply_torque_range(DriveFirmware::k08bfade, flash).max, static_cast<double>(21.84f));
  // 10 N m sent over +-18 arrives on a +-21.84 drive as 12.13 N m: the mismatch the config fixes
  const MotorRanges old = motor_ranges(DriveFirmware::k90061ee, flash);
  const CanFrame f = encode_motor_command(1, {0, 0, 0, 0, 10.0}, old);
  MotorFrameKind kind;
  MotorCommand got;
  DecodeStats stats;
  ASSERT_EQ(decode_motor_frame(f, 1, current_drive(), kind, got, stats), DecodeResult::kOk);
  EXPECT_NEAR(got.t, 12.13, 0.01);
}

TEST(FirmwareBytes, DriveReplyTable) {
  struct Row {
    DriveFirmware fw;
    MotorReply r;
    std::vector<int> want;
  };
  const Row rows[] = {
      // at rest: p 0x7FFF, v 0x7FF, t 0x7FF; 63b3d11 and 90061ee send 6 bytes
      {DriveFirmware::k63b3d11, {3, 0, 0, 0}, {0x03, 0x7F, 0xFF, 0x7F, 0xF7, 0xFF}},
      {DriveFirmware::k90061ee, {3, 0, 0, 0}, {0x03, 0x7F, 0xFF, 0x7F, 0xF7, 0xFF}},
      // 08bfade adds byte 6, v_max - v_ref (the voltage margin, not the bus voltage): at rest in
      // motor mode on 24 V, v_max = OVERMODULATION 1.0 * 24 * (DTC_MAX 0.94 - 0) / sqrt(3) =
      // 13.025 V, * 255 / 40 = 83.03 -> 0x53 (00 after boot: neither is computed in the menu)
      {DriveFirmware::k08bfade,
       {3, 0, 0, kNaN, 0, 24.0 * 0.94f / std::sqrt(3.0f)},
       {0x03, 0x7F, 0xFF, 0x7F, 0xF7, 0xFF, 0x53}},
      {DriveFirmware::k08bfade, {3, 0, 0, kNaN, 0, 0}, {0x03, 0x7F, 0xFF, 0x7F, 0xF7, 0xFF, 0x00}},
      // range ends: p +12.5 -> 65535, v -65 -> 0, 40 V -> 255; t exactly +21.84 N m is not the
      // top code: in float, 21.84f - -21.84f = 43.68f, times 4095 is 178869.59 (rounded down),
      // divided by 43.68f is 4094.9998, truncated to 4094 = 0xFFE (the top code takes 21.840004)
      {DriveFirmware::k08bfade,
       {5, 12.5, -65, kNaN, 21.84, 40.0},
       {0x05, 0xFF, 0xFF, 0x00, 0x0F, 0xFE, 0xFF}},
      // -21.84 N m is code 0 exactly (0 * 4095 / 43.68f)
      {DriveFirmware::k08bfade,
       {5, -12.5, 65, kNaN, -21.84, 0.0},
       {0x05, 0x00, 0x00, 0xFF, 0xF0, 0x00, 0x00}},
      // no clamp: 13 rad is 25.5 * 65535 / 25 = 66845.7 -> 66845 = 0x1051D, stored as 0x051D
      // (reads -12.0006 rad)
      {DriveFirmware::k63b3d11, {1, 13.0, 0, 0}, {0x01, 0x05, 0x1D, 0x7F, 0xF7, 0xFF}},
  };
  for (const Row& row : rows) {
    const MotorRanges r = motor_ranges(row.fw, {40.0, 0.091, 6.0, 5.0});
    const CanFrame f = encode_motor_reply(0, row.r, r);
    EXPECT_EQ(first_bytes(f), row.want) << to_string(row.fw) << " p " << row.r.p;
    MotorReply got;
    DecodeStats stats;
    ASSERT_EQ(decode_motor_reply(f, 0, row.r.id, r, got, stats), DecodeResult::kOk);
    EXPECT_EQ(got.bytes, static_cast<int>(row.want.size()));
  }
  MotorReply got;
  DecodeStats stats;
  const MotorRanges r = current_drive();
  decode_motor_reply(encode_motor_reply(0, {1, 13.0, 0, 0}, r), 0, 1, r, got, stats);
  EXPECT_NEAR(got.p, -12.0006, 1e-4);  // the wrap the backend reports by continuity
}

TEST(FirmwareBytes, ReplyOfEitherLengthDecodes) {
  const MotorRanges r = current_drive();
  CanFrame f = encode_motor_reply(0, {2, 1.0, 0, kNaN, 3.5, 13.0}, r);
  DecodeStats stats;
  MotorReply got;
  ASSERT_EQ(decode_motor_reply(f, 0, 2, r, got, stats), DecodeResult::kOk);
  // 7 bytes: the peak and the margin, and no measured torque
  EXPECT_NEAR(got.voltage_margin, 13.0, 40.0 / 255);
  EXPECT_NEAR(got.peak_torque, 3.5, 0.011);
  EXPECT_TRUE(std::isnan(got.torque));
  EXPECT_TRUE(std::isnan(reply_to_joint(got, MotorConfig{}).tau));
  f.len = 6;
  ASSERT_EQ(decode_motor_reply(f, 0, 2, r, got, stats), DecodeResult::kOk);
  // 6 bytes: the measured torque (i_q_filt*KT*GR), no peak, no margin
  EXPECT_NEAR(got.torque, 3.5, 0.011);
  EXPECT_NEAR(reply_to_joint(got, MotorConfig{}).tau, 3.5, 0.011);
  EXPECT_TRUE(std::isnan(got.peak_torque));
  EXPECT_TRUE(std::isnan(got.voltage_margin));
  f.len = 8;
  EXPECT_EQ(decode_motor_reply(f, 0, 2, r, got, stats), DecodeResult::kWrongLength);
}

TEST(FirmwareBytes, BoardModeFrame) {
  const CanFrame f = encode_board_mode(BoardIds{}, BoardMode::kCurrentControl);
  EXPECT_EQ(f.id, 80u);
  EXPECT_TRUE(f.fd());
  EXPECT_EQ(f.data[7], 0xFC);
  EXPECT_EQ(encode_board_mode(BoardIds{}, BoardMode::kPositionControl).data[7], 0xFD);
}

// eb563df's transmit headers ask for BRS, but its FDCAN1 is initialised FD_NO_BRS (fdcan.c
// 97c616c, the .ioc), so the state frames leave without it; ours switch to the 5 Mbit/s data
// phase the board's DBTP is set to. The decoders take a state frame either way.
TEST(FirmwareBytes, BoardSendsFdWithoutBitRateSwitchAndWeSendWithIt) {
  const GripperRanges r;
  const BoardIds ids;
  const CanFrame joints = encode_gripper_joints(ids, GripperJoints{}, r);
  const CanFrame sensors = encode_gripper_sensors(ids, GripperSensors{}, r);
  EXPECT_EQ(joints.flags, CanFrame::kFd);
  EXPECT_EQ(sensors.flags, CanFrame::kFd);
  EXPECT_EQ(encode_board_mode(ids, BoardMode::kCurrentControl).flags,
            CanFrame::kFd | CanFrame::kBrs);
  for (const CanFrame& f : encode_gripper_command(ids, GripperCommand{}, JointTarget{}, r)) {
    EXPECT_EQ(f.flags, CanFrame::kFd | CanFrame::kBrs);
  }
  DecodeStats stats;
  GripperJoints got;
  CanFrame switched = joints;
  switched.flags |= CanFrame::kBrs;
  EXPECT_EQ(decode_gripper_joints(joints, ids, r, got, stats), DecodeResult::kOk);
  EXPECT_EQ(decode_gripper_joints(switched, ids, r, got, stats), DecodeResult::kOk);
}

TEST(FirmwareBytes, BoardCommandFrames) {
  const GripperRanges r;
  GripperCommand c{};
  // left MCP (our index 1) goes to the board's slot 0; left abd (our 0) to slot 3
  c[1] = {0.0, 0.0, 2.5, 0.05, 0.0};   // kp 2.5*50 = 125 -> 1023.75 -> 0x3FF; kd 2.5 -> 0x3FF
  c[0] = {0.0, 0.0, 10.0, 0.2, 1.44};  // the ends: kp 500, kd 10, t 72 -> 0xFFF each
  const auto frames = encode_gripper_command(BoardIds{}, c, JointTarget{}, r);
  EXPECT_EQ(frames[0].id, 3u);
  EXPECT_EQ(frames[1].id, 4u);
  EXPECT_EQ(frames[0].len, 48);
  EXPECT_EQ(first_bytes(frames[0], 8),
            (std::vector<int>{0x7F, 0xFF, 0x7F, 0xF3, 0xFF, 0x3F, 0xF7, 0xFF}));
  EXPECT_EQ(std::vector<int>(frames[0].data.begin() + 24, frames[0].data.begin() + 32),
            (std::vector<int>{0x7F, 0xFF, 0x7F, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}));
  // an all-zero target: p 0x7FFF, v 0x7FF, kp kd 0, t 0 -> 72 * 4095 / 144 = 2047.5 -> 0x7FF
  EXPECT_EQ(std::vector<int>(frames[1].data.begin() + 32, frames[1].data.begin() + 40),
            (std::vector<int>{0x7F, 0xFF, 0x7F, 0xF0, 0x00, 0x00, 0x07, 0xFF}));
  BoardFrameKind kind;
  BoardMode mode;
  GripperCommand got{};
  JointTarget wrist;
  DecodeStats stats;
  ASSERT_EQ(decode_board_frame(frames[0], BoardIds{}, r, kind, mode, got, wrist, stats),
            DecodeResult::kOk);
  EXPECT_EQ(kind, BoardFrameKind::kLeftCommand);
  EXPECT_NEAR(got[1].kp, 2.5, 500.0 / 4095 / 50);
  EXPECT_NEAR(got[0].tau_ff, 1.44, 1e-9);
}

TEST(FirmwareBytes, BoardJointStateFrame) {
  const GripperRanges r;
  GripperJoints s;
  s.tau[1] = 1.44;    // left MCP at the torque end: 72 -> 4095; board slot 0
  s.q[4 + 0] = 12.5;  // right abd at the position end -> 65535; board slot 7
  const CanFrame f = encode_gripper_joints(BoardIds{}, s, r);
  EXPECT_EQ(f.id, 1u);
  EXPECT_EQ(f.len, 48);
  EXPECT_EQ(first_bytes(f, 5), (std::vector<int>{0x7F, 0xFF, 0x7F, 0xFF, 0xFF}));
  EXPECT_EQ(std::vector<int>(f.data.begin() + 35, f.data.begin() + 40),
            (std::vector<int>{0xFF, 0xFF, 0x7F, 0xF7, 0xFF}));
  GripperJoints got;
  DecodeStats stats;
  ASSERT_EQ(decode_gripper_joints(f, BoardIds{}, r, got, stats), DecodeResult::kOk);
  EXPECT_NEAR(got.tau[1], 1.44, 1e-9);
  EXPECT_NEAR(got.q[4], 12.5, 1e-9);
}

TEST(FirmwareBytes, BoardSensorFrameAndToFMapping) {
  const GripperRanges r;
  GripperSensors s;
  // zero force and angles: fx, fy 20 * 4095 / 40 = 2047.5 -> 0x7FF; fz 30 * 4095 / 60 -> 0x7FF;
  // 0 deg over -135..45: 135 * 4095 / 180 = 3071.25 -> 0xBFF
  s.tof[0] = {50, 0, 70, 255, 100};
  s.palm_tof = 255;
  const CanFrame f = encode_gripper_sensors(BoardIds{}, s, r);
  EXPECT_EQ(f.id, 2u);
  EXPECT_EQ(first_bytes(f, 8), (std::vector<int>{0x07, 0xFF, 0x7F, 0xF7, 0xFF, 0xBF, 0xFB, 0xFF}));
  EXPECT_EQ(std::vector<int>(f.data.begin() + 16, f.data.begin() + 21),
            (std::vector<int>{50, 0, 70, 255, 100}));
  EXPECT_EQ(f.data[26], 255);
  GripperSensors got;
  DecodeStats stats;
  ASSERT_EQ(decode_gripper_sensors(f, BoardIds{}, r, got, stats), DecodeResult::kOk);
  SensorFrame out;
  apply_gripper_sensors(got, r, 0.05, out);
  // forward: the mean of raw 0 and 2 (both readings); inward: raw 1 is "no reading" (0), raw 3
  // out of range (255): no reading; outward: raw 4
  EXPECT_TRUE(out.proximity_valid[kFwdL]);
  EXPECT_NEAR(out.proximity[kFwdL], 0.060, 1e-12);
  EXPECT_FALSE(out.proximity_valid[kInL]);
  EXPECT_NEAR(out.proximity[kInL], 0.200, 1e-12);
  EXPECT_NEAR(out.proximity[kOutL], 0.100, 1e-12);
  EXPECT_FALSE(out.proximity_valid[kPalm]);
  EXPECT_NEAR(out.tip[0].force[2], 0.0, 60.0 / 4095);
  EXPECT_FALSE(out.tip[0].in_contact);
}

}  // namespace
}  // namespace rg::hw

namespace rg::hw {
namespace {

// Bytes 26..45 of the sensor frame (pack_reply48_sens): palm ToF, palm FSR 1 and 2, then per
// phalanx 1..4 a ToF byte and two FSRs, 12 bits each packed a[11:4], a[3:0]<<4 | b[11:8], b[7:0].
TEST(FirmwareBytes, SensorFrameExtrasTableAndThePhalanxOneQuirk) {
  GripperSensors s;
  s.palm_tof = 0x21;
  s.palm_fsr = {0xABC, 0x123};
  s.phalanx_tof = {0x11, 0x50, 0x60, 0x70};
  s.phalanx_fsr = {{{0, 0}, {0x456, 0x789}, {0xFFF, 0x000}, {0x001, 0x800}}};
  const GripperRanges r;
  const CanFrame f = encode_gripper_sensors(BoardIds{}, s, r);
  const std::vector<int> want = {0x21, 0xAB, 0xC1, 0x23, 0x11, 0x00, 0x00, 0x00, 0x50, 0x45,
                                 0x67, 0x89, 0x60, 0xFF, 0xF0, 0x00, 0x70, 0x00, 0x18, 0x00};
  for (int i = 0; i < 20; ++i) EXPECT_EQ(f.data[26 + i], want[i]) << "byte " << 26 + i;
  EXPECT_EQ(f.data[46], 0);  // 46, 47 free
  GripperSensors got;
  DecodeStats stats;
  ASSERT_EQ(decode_gripper_sensors(f, BoardIds{}, r, got, stats), DecodeResult::kOk);
  SensorFrame frame;
  apply_gripper_sensors(got, r, 0.05, frame);
  const SensorExtras& x = frame.extras;
  EXPECT_TRUE(x.present);
  EXPECT_EQ(x.palm_fsr[0], 0xABC);
  EXPECT_EQ(x.palm_fsr[1], 0x123);
  // eb563df's phalanx-1 handler writes palm[1..2] (dxl_control.cpp): the palm FSRs may be
  // phalanx 1's, and phalanx 1's own FSR bytes (31..33, always 0) are no reading
  EXPECT_TRUE(x.palm_fsr_may_be_phalanx1);
  EXPECT_EQ(x.phalanx_fsr[0][0], -1);
  EXPECT_EQ(x.phalanx_fsr[0][1], -1);
  EXPECT_EQ(x.phalanx_tof[0], 0x11);
  EXPECT_EQ(x.phalanx_tof[1], 0x50);
  EXPECT_EQ(x.phalanx_fsr[1][0], 0x456);
  EXPECT_EQ(x.phalanx_fsr[1][1], 0x789);
  EXPECT_EQ(x.phalanx_fsr[2][0], 0xFFF);
  EXPECT_EQ(x.phalanx_fsr[3][1], 0x800);
}

}  // namespace
}  // namespace rg::hw
