#pragma once
// How far a value may move through a codec's round trip: within one quantization step of its
// field (wire/quantize.h), below and never above.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wire/quantize.h"

namespace rg::testing {

// Our encoders truncate in double: decode(encode(x)) is at most one step below x, never above,
// each bound within `slack`.
inline void expect_within_step(double x, double back, hw::Range r, int bits, double slack) {
  EXPECT_LE(back, x + slack) << x;
  EXPECT_GT(back, x - hw::quantum(r, bits) - slack) << x;
}

// The firmware packs in float: one step below, or float rounding of the range's magnitude above.
// `unit` scales the range to the value's unit (degrees on the wire, radians here).
inline void expect_within_float_step(double x, double back, hw::Range r, int bits,
                                     double unit = 1.0) {
  const double eps = 1e-6 * std::max(std::abs(r.min), std::abs(r.max)) * unit;
  EXPECT_LE(back, x + eps) << x;
  EXPECT_GT(back, x - hw::quantum(r, bits) * unit - eps) << x;
}

}  // namespace rg::testing
