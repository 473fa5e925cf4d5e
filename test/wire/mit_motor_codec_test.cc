// The MIT motor protocol against hw/README.md ("MIT drive frames"): byte layout, quantization,
// special frames, and rejection of malformed frames.

#include "wire/mit_motor_codec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "support/codec_steps.h"

namespace rg::hw {
namespace {

// the frame's `len` data bytes
std::vector<std::uint8_t> payload(const CanFrame& f) {
  return std::vector<std::uint8_t>(f.data.begin(), f.data.begin() + f.len);
}

using rg::testing::expect_within_float_step;
using rg::testing::expect_within_step;

// x -> decode(encode(x)) truncates: the result is at most one step below x, never above, within
// a billionth of the step.
double step_slack(Range r, int bits) { return 1e-9 * quantum(r, bits); }

TEST(MitMotorCodec, CommandRoundTripWithinOneStepOverEachRange) {
  const MotorRanges r;
  MotorFrameKind kind;
  DecodeStats stats;
  const int n = 20001;
  for (int k = 0; k < n; ++k) {
    const double a = static_cast<double>(k) / (n - 1);
    auto lerp = [a](Range rg) { return rg.min + a * (rg.max - rg.min); };
    const MotorCommand c{lerp(r.p), lerp(r.v), lerp(r.kp), lerp(r.kd), lerp(r.t)};
    MotorCommand back;
    ASSERT_EQ(decode_motor_frame(encode_motor_command(5, c, r), 5, r, kind, back, stats),
              DecodeResult::kOk);
    // the all-ones corner is the enter-motor-mode pattern's neighbour, never the pattern itself
    ASSERT_EQ(kind, MotorFrameKind::kCommand);
    expect_within_step(c.p, back.p, r.p, kPositionBits, step_slack(r.p, kPositionBits));
    expect_within_step(c.v, back.v, r.v, kFieldBits, step_slack(r.v, kFieldBits));
    expect_within_step(c.kp, back.kp, r.kp, kFieldBits, step_slack(r.kp, kFieldBits));
    expect_within_step(c.kd, back.kd, r.kd, kFieldBits, step_slack(r.kd, kFieldBits));
    expect_within_step(c.t, back.t, r.t, kFieldBits, step_slack(r.t, kFieldBits));
  }
  EXPECT_EQ(stats.accepted, static_cast<std::uint64_t>(n));
}

// The drive packs its reply in float (firmware_float_to_int): a value lands at most one step
// below, never more than float rounding of the range's magnitude above.
TEST(MitMotorCodec, ReplyRoundTripWithinOneStepOverEachRange) {
  MotorRanges r;
  r.p = {-4.0, 7.0};  // per-motor ranges are honoured
  r.t_reply = {-21.84, 21.84};
  DecodeStats stats;
  for (int bytes : {6, 7}) {
    r.reply_bytes = bytes;
    for (int k = 0; k <= 5000; ++k) {
      const double a = k / 5000.0;
      const double t = r.t_reply.min + a * (r.t_reply.max - r.t_reply.min);
      const MotorReply m{
          9, r.p.min + a * (r.p.max - r.p.min), r.v.max - a * (r.v.max - r.v.min), t, t, 40.0 * a};
      MotorReply back;
      ASSERT_EQ(decode_motor_reply(encode_motor_reply(0, m, r), 0, 9, r, back, stats),
                DecodeResult::kOk);
      EXPECT_EQ(back.id, 9);
      EXPECT_EQ(back.bytes, bytes);
      expect_within_float_step(m.p, back.p, r.p, kPositionBits);
      expect_within_float_step(m.v, back.v, r.v, kFieldBits);
      expect_within_float_step(t, back.torque_field(), r.t_reply, kFieldBits);
      if (bytes == 7) {
        expect_within_float_step(m.voltage_margin, back.voltage_margin, kVoltageMarginRange, 8);
        EXPECT_TRUE(std::isnan(back.torque));
      } else {
        EXPECT_TRUE(std::isnan(back.voltage_margin));
        EXPECT_TRUE(std::isnan(back.peak_torque));
      }
    }
  }
}

TEST(MitMotorCodec, CommandBytesFollowTheLayout) {
  const MotorRanges r;
  // zero everything: p and v and t sit just below mid-scale (truncation), gains at 0
  CanFrame f = encode_motor_command(3, {0, 0, 0, 0, 0}, r);
  EXPECT_EQ(f.id, 3u);
  EXPECT_FALSE(f.fd());
  EXPECT_EQ(payload(f),
            (std::vector<std::uint8_t>{0x7F, 0xFF, 0x7F, 0xF0, 0x00, 0x00, 0x07, 0xFF}));
  // p at min, v at mid, kp and kd at half scale, t at max
  f = encode_motor_command(3, {-12.5, 0.0, 250.0, 2.5, 18.0}, r);
  EXPECT_EQ(payload(f),
            (std::vector<std::uint8_t>{0x00, 0x00, 0x7F, 0xF7, 0xFF, 0x7F, 0xFF, 0xFF}));
  // out of range saturates; NaN goes to the minimum
  f = encode_motor_command(3, {100.0, -1e9, 1e9, -1.0, std::nan("")}, r);
  EXPECT_EQ(payload(f),
            (std::vector<std::uint8_t>{0xFF, 0xFF, 0x00, 0x0F, 0xFF, 0x00, 0x00, 0x00}));
}

TEST(MitMotorCodec, ReplyBytesFollowTheLayout) {
  const MotorRanges r;
  const CanFrame f = encode_motor_reply(0, {3, 0.0, 0.0, 0.0}, r);
  EXPECT_EQ(f.id, 0u);
  EXPECT_EQ(payload(f), (std::vector<std::uint8_t>{0x03, 0x7F, 0xFF, 0x7F, 0xF7, 0xFF}));
  // default ranges: the reply torque over +-18 N m (36 * 4095 / 36 is exact in float)
  const CanFrame g = encode_motor_reply(0, {7, 12.5, -65.0, 18.0}, r);
  EXPECT_EQ(payload(g), (std::vector<std::uint8_t>{0x07, 0xFF, 0xFF, 0x00, 0x0F, 0xFF}));
  // the drive does not clamp: 40 N m is 58 * 4095 / 36 = 6597.5 -> 6597 = 0x19C5; t >> 8 = 0x19
  // is added onto byte 4 (over the velocity nibble, here 0), so the reply reads garbage
  const CanFrame h = encode_motor_reply(0, {7, 0.0, -65.0, 40.0}, r);
  EXPECT_EQ(h.data[4], 0x19);
  EXPECT_EQ(h.data[5], 0xC5);
}

TEST(MitMotorCodec, SpecialFrames) {
  const std::vector<std::uint8_t> ff7 = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  auto with = [&](std::uint8_t code) {
    auto v = ff7;
    v.push_back(code);
    return v;
  };
  EXPECT_EQ(payload(encode_motor_special(2, MotorFrameKind::kEnter)), with(0xFC));
  EXPECT_EQ(payload(encode_motor_special(2, MotorFrameKind::kExit)), with(0xFD));
  EXPECT_EQ(payload(encode_motor_special(2, MotorFrameKind::kZero)), with(0xFE));
  const MotorRanges r;
  DecodeStats stats;
  MotorCommand c;
  MotorFrameKind kind;
  for (MotorFrameKind k : {MotorFrameKind::kEnter, MotorFrameKind::kExit, MotorFrameKind::kZero}) {
    ASSERT_EQ(decode_motor_frame(encode_motor_special(2, k), 2, r, kind, c, stats),
              DecodeResult::kOk);
    EXPECT_EQ(kind, k);
  }
  // FF x7 then another code is an ordinary command
  CanFrame f = encode_motor_special(2, MotorFrameKind::kEnter);
  f.data[7] = 0xFB;
  ASSERT_EQ(decode_motor_frame(f, 2, r, kind, c, stats), DecodeResult::kOk);
  EXPECT_EQ(kind, MotorFrameKind::kCommand);
}

TEST(MitMotorCodec, MalformedFramesAreRejectedAndCounted) {
  const MotorRanges r;
  DecodeStats stats;
  MotorReply reply;
  CanFrame f = encode_motor_reply(0, {4, 1.0, 2.0, 3.0}, r);
  EXPECT_EQ(decode_motor_reply(f, 1, 4, r, reply, stats), DecodeResult::kWrongId);
  CanFrame short_frame = f;
  short_frame.len = 5;
  EXPECT_EQ(decode_motor_reply(short_frame, 0, 4, r, reply, stats), DecodeResult::kWrongLength);
  CanFrame fd = f;
  fd.flags = CanFrame::kFd;
  EXPECT_EQ(decode_motor_reply(fd, 0, 4, r, reply, stats), DecodeResult::kWrongLength);
  // a reply naming a motor that is not the one expected (or none of ours)
  EXPECT_EQ(decode_motor_reply(f, 0, 5, r, reply, stats), DecodeResult::kOutOfRange);
  EXPECT_EQ(decode_motor_reply(f, 0, -1, r, reply, stats), DecodeResult::kOutOfRange);
  CanFrame ext = f;
  ext.flags = CanFrame::kExtended;
  EXPECT_EQ(decode_motor_reply(ext, 0, 4, r, reply, stats), DecodeResult::kWrongId);

  MotorCommand c;
  MotorFrameKind kind;
  CanFrame cmd = encode_motor_command(4, {}, r);
  EXPECT_EQ(decode_motor_frame(cmd, 5, r, kind, c, stats), DecodeResult::kWrongId);
  cmd.len = 6;
  EXPECT_EQ(decode_motor_frame(cmd, 4, r, kind, c, stats), DecodeResult::kWrongLength);

  EXPECT_EQ(stats.wrong_id, 3u);
  EXPECT_EQ(stats.wrong_length, 3u);
  EXPECT_EQ(stats.out_of_range, 2u);
  EXPECT_EQ(stats.accepted, 0u);
  EXPECT_EQ(stats.rejected(), 8u);
}

}  // namespace
}  // namespace rg::hw
