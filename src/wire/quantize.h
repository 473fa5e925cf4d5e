#pragma once
// The fixed-point maps of the MIT motor protocol, used for every field on the wire:
// x -> (x - min) (2^bits - 1) / (max - min), truncated; back: u (max - min) / (2^bits - 1) + min.
// Values outside [min, max] saturate (NaN goes to min: a codec never produces undefined bits).

#include <cstdint>

namespace rg::hw {

struct Range {
  double min = 0.0;
  double max = 0.0;
};

// Truncation forgives a millionth of a code: a decoded value lands a few ulps below its code
// (u (max - min) / top + min is rounded), and must encode back to that code (fuzzing found
// decode -> encode dropping a code, e.g. 12 -> 11 for t in [-18, 18]).
inline constexpr double kCodeSlack = 1e-6;

// Whether float_to_uint saturates `x` to a range end (the clamp wire_clamps.h counts).
inline bool saturates(double x, Range r) { return !(x >= r.min) || x > r.max; }

inline std::uint32_t float_to_uint(double x, Range r, int bits) {
  const double top = static_cast<double>((1u << bits) - 1);
  if (saturates(x, r)) x = x > r.max ? r.max : r.min;
  const double u = (x - r.min) * top / (r.max - r.min) + kCodeSlack;
  return u >= top ? (1u << bits) - 1 : static_cast<std::uint32_t>(u);
}

// The firmware's own float_to_uint (motorcontrol Core/Src/math_ops.c): float maths, truncated
// toward zero by the int cast, no clamping. Only the robot's side (the emulator) packs this way.
inline int firmware_float_to_int(double x, Range r, int bits) {
  const float span = static_cast<float>(r.max) - static_cast<float>(r.min);
  const float top = static_cast<float>((1 << bits) - 1);
  const float u = (static_cast<float>(x) - static_cast<float>(r.min)) * top / span;
  if (!(u > -2.0e9f && u < 2.0e9f)) return 0;  // NaN or absurd: what the cast leaves undefined
  return static_cast<int>(u);
}

inline double uint_to_float(std::uint32_t u, Range r, int bits) {
  return static_cast<double>(u) * (r.max - r.min) / static_cast<double>((1u << bits) - 1) + r.min;
}

// One quantization step of a field.
inline double quantum(Range r, int bits) {
  return (r.max - r.min) / static_cast<double>((1u << bits) - 1);
}

// Two 12-bit values in three bytes, as the MIT layout packs them: a[11:4], a[3:0] b[11:8], b[7:0].
inline void pack12x2(std::uint32_t a, std::uint32_t b, std::uint8_t* out) {
  out[0] = static_cast<std::uint8_t>(a >> 4);
  out[1] = static_cast<std::uint8_t>(((a & 0xF) << 4) | ((b >> 8) & 0xF));
  out[2] = static_cast<std::uint8_t>(b);
}
inline void unpack12x2(const std::uint8_t* in, std::uint32_t& a, std::uint32_t& b) {
  a = (std::uint32_t{in[0]} << 4) | (in[1] >> 4);
  b = ((std::uint32_t{in[1]} & 0xF) << 8) | in[2];
}

}  // namespace rg::hw
