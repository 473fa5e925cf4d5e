#include "wire/quantize.h"

#include <gtest/gtest.h>

#include <cmath>

#include "wire/gripper_codec.h"
#include "wire/mit_motor_codec.h"

namespace rg::hw {
namespace {

// Every code of every wire field decodes to a value that encodes back to that code: whoever
// relays a decoded value (the emulator, sim.wire_codecs) must not drift it by a code. Truncation
// without slack failed this, e.g. t code 12 in [-18, 18] came back as 11 (found by fuzzing).
void expect_codes_survive(Range r, int bits) {
  for (std::uint32_t u = 0; u < (1u << bits); ++u) {
    ASSERT_EQ(float_to_uint(uint_to_float(u, r, bits), r, bits), u)
        << "[" << r.min << ", " << r.max << "] " << bits << " bits";
  }
}

TEST(Quantize, EveryMotorCodeDecodesAndEncodesBackToItself) {
  const MotorRanges m;
  expect_codes_survive(m.p, kPositionBits);
  // t and t_reply of the lab drives (08bfade, I_MAX 40 A, KT 0.091, GR 6) and a widened kd
  for (Range r : {m.v, m.kp, m.kd, m.t, m.t_reply, Range{-21.84, 21.84}, Range{0.0, 12.0}}) {
    expect_codes_survive(r, kFieldBits);
  }
}

TEST(Quantize, EveryGripperCodeDecodesAndEncodesBackToItself) {
  const GripperRanges g;
  expect_codes_survive(g.p, kPositionBits);
  // gains and torque travel times the board scale (KP 0..500, KD 0..10, T -72..72)
  const auto s = [&](Range r) { return Range{r.min * g.scale, r.max * g.scale}; };
  for (Range r : {g.v, g.kp, g.kd, g.t, s(g.kp), s(g.kd), s(g.t), g.force_t, g.force_n, g.angle}) {
    expect_codes_survive(r, kFieldBits);
  }
}

TEST(Quantize, TruncatesAndSaturatesAsTheMitFirmware) {
  const Range r{-1.0, 1.0};
  const double q = quantum(r, 12);
  EXPECT_EQ(float_to_uint(-1.0, r, 12), 0u);
  EXPECT_EQ(float_to_uint(-1.0 + 0.999 * q, r, 12), 0u);  // truncated, not rounded
  EXPECT_EQ(float_to_uint(-1.0 + 1.001 * q, r, 12), 1u);
  EXPECT_EQ(float_to_uint(5.0, r, 12), 4095u);
  EXPECT_EQ(float_to_uint(-5.0, r, 12), 0u);
  EXPECT_EQ(float_to_uint(std::nan(""), r, 12), 0u);  // NaN goes to min
}

}  // namespace
}  // namespace rg::hw
