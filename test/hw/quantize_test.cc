#include "hw/quantize.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hw/gripper_codec.h"
#include "hw/mit_motor_codec.h"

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
  for (Range r : {m.v, m.kp, m.kd, m.t, m.i, Range{0.0, 12.0}}) expect_codes_survive(r, kFieldBits);
}

TEST(Quantize, EveryGripperCodeDecodesAndEncodesBackToItself) {
  const GripperRanges g;
  expect_codes_survive(g.p, kPositionBits);
  for (Range r : {g.v, g.kp, g.kd, g.t, g.force, g.theta, g.phi}) {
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
