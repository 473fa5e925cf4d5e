#pragma once
// One CAN 2.0 or CAN FD frame as the transports carry it, independent of linux/can.h so that the
// codecs and the backend stay plain C++ (only the SocketCAN transport sees the kernel's struct).

#include <array>
#include <cstdint>

namespace rg::hw {

struct CanFrame {
  static constexpr std::uint8_t kFd = 1 << 0;        // a CAN FD frame (up to 64 data bytes)
  static constexpr std::uint8_t kBrs = 1 << 1;       // FD bit-rate switch for the data phase
  static constexpr std::uint8_t kExtended = 1 << 2;  // 29-bit identifier
  static constexpr std::uint8_t kKnownFlags = kFd | kBrs | kExtended;

  std::uint32_t id = 0;    // 11-bit (or 29-bit with kExtended) identifier
  std::uint8_t flags = 0;  // kFd | kBrs | kExtended
  std::uint8_t len = 0;    // data bytes: 0..8, FD also 12, 16, 20, 24, 32, 48, 64
  std::array<std::uint8_t, 64> data{};

  bool fd() const { return flags & kFd; }
};

// A received frame with the time it arrived [s], CLOCK_MONOTONIC (the kernel's receive stamp
// where the socket provides one).
struct RxFrame {
  CanFrame frame;
  double stamp = 0.0;
};

// The lengths a CAN (FD) data field can have.
inline bool valid_can_length(std::uint8_t len, bool fd) {
  if (len <= 8) return true;
  if (!fd) return false;
  return len == 12 || len == 16 || len == 20 || len == 24 || len == 32 || len == 48 || len == 64;
}

// The identifier fits its format (11 or 29 bits).
inline bool valid_can_id(std::uint32_t id, std::uint8_t flags) {
  return id <= ((flags & CanFrame::kExtended) ? 0x1FFFFFFFu : 0x7FFu);
}

}  // namespace rg::hw
