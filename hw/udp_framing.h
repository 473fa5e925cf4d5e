#pragma once
// CAN frames in UDP datagrams, one frame per datagram (hw/README.md, "UDP framing"):
//
//   [0..1] magic 'r' 'g'   [2] version 1   [3] flags (bit0 FD, bit1 BRS, bit2 extended id)
//   [4..7] id, big-endian  [8] len         [9 .. 9+len) data
//   [9+len .. 11+len) CRC-16/CCITT-FALSE of bytes [0, 9+len), big-endian
//
// Pure functions: parsing validates every field, so a corrupt datagram is rejected, never
// half-used.

#include <cstddef>
#include <cstdint>

#include "wire/can_frame.h"

namespace rg::hw {

inline constexpr std::size_t kUdpHeaderBytes = 9;
inline constexpr std::size_t kUdpMaxDatagram = kUdpHeaderBytes + 64 + 2;
inline constexpr std::uint8_t kUdpVersion = 1;

enum class UdpParseResult {
  kOk,
  kTooShort,
  kBadMagic,
  kBadVersion,
  kBadFlags,
  kBadId,
  kBadLength,
  kBadCrc
};

// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF): "123456789" -> 0x29B1.
std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t size);

// Writes the datagram into `out` (at least kUdpMaxDatagram bytes); returns its size.
std::size_t encode_udp_datagram(const CanFrame& frame, std::uint8_t* out);

UdpParseResult parse_udp_datagram(const std::uint8_t* data, std::size_t size, CanFrame& frame);

const char* to_string(UdpParseResult r);

}  // namespace rg::hw
