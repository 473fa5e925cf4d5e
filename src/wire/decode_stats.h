#pragma once
// Why a received frame was not used, and how often. Every decoder takes the stats of whoever
// owns the bus, so a rejected frame is always counted.

#include <cstdint>

namespace rg::hw {

enum class DecodeResult {
  kOk,
  kWrongId,      // not the id this decoder handles
  kWrongLength,  // wrong data length or CAN 2.0 / FD format
  kOutOfRange,   // a field outside its defined values (reserved bits, unknown motor, ToF code)
};

struct DecodeStats {
  std::uint64_t accepted = 0;
  std::uint64_t wrong_id = 0;
  std::uint64_t wrong_length = 0;
  std::uint64_t out_of_range = 0;

  std::uint64_t rejected() const { return wrong_id + wrong_length + out_of_range; }
  // Counts `r`; true when the frame was accepted.
  bool record(DecodeResult r) {
    switch (r) {
      case DecodeResult::kOk:
        ++accepted;
        return true;
      case DecodeResult::kWrongId:
        ++wrong_id;
        break;
      case DecodeResult::kWrongLength:
        ++wrong_length;
        break;
      case DecodeResult::kOutOfRange:
        ++out_of_range;
        break;
    }
    return false;
  }
};

}  // namespace rg::hw
