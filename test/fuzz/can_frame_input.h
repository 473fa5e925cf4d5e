#pragma once
// A fuzz input as a received CAN frame: [0] flags, [1..2] id (big-endian), [3] len, then data.
// Whatever the bytes, the frame is one a transport could hand over except for the fields the
// decoders must check themselves (id, flags, len up to 255, bytes past len zero).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "wire/can_frame.h"
#include "wire/quantize.h"

namespace rg::fuzz {

inline hw::CanFrame can_frame_of(const std::uint8_t* data, std::size_t size) {
  hw::CanFrame f;
  if (size < 4) return f;
  f.flags = data[0];
  f.id = (std::uint32_t{data[1]} << 8) | data[2];
  f.len = data[3];
  std::memcpy(f.data.data(), data + 4, std::min<std::size_t>(size - 4, f.data.size()));
  return f;
}

// A decoded field: finite and inside its wire range (up to rounding of the last code).
inline bool in_range(double x, hw::Range r) {
  const double slack = 1e-9 * (r.max - r.min);
  return std::isfinite(x) && x >= r.min - slack && x <= r.max + slack;
}

inline bool same_payload(const hw::CanFrame& a, const hw::CanFrame& b) {
  return a.len == b.len && std::memcmp(a.data.data(), b.data.data(), a.len) == 0;
}

}  // namespace rg::fuzz
