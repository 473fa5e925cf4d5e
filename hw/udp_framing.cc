#include "hw/udp_framing.h"

#include <cstring>

namespace rg::hw {

std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t size) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= static_cast<std::uint16_t>(data[i] << 8);
    for (int b = 0; b < 8; ++b) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

std::size_t encode_udp_datagram(const CanFrame& frame, std::uint8_t* out) {
  out[0] = 'r';
  out[1] = 'g';
  out[2] = kUdpVersion;
  out[3] = frame.flags & CanFrame::kKnownFlags;
  out[4] = static_cast<std::uint8_t>(frame.id >> 24);
  out[5] = static_cast<std::uint8_t>(frame.id >> 16);
  out[6] = static_cast<std::uint8_t>(frame.id >> 8);
  out[7] = static_cast<std::uint8_t>(frame.id);
  const std::uint8_t len = frame.len > 64 ? 64 : frame.len;
  out[8] = len;
  std::memcpy(out + kUdpHeaderBytes, frame.data.data(), len);
  const std::size_t body = kUdpHeaderBytes + len;
  const std::uint16_t crc = crc16_ccitt(out, body);
  out[body] = static_cast<std::uint8_t>(crc >> 8);
  out[body + 1] = static_cast<std::uint8_t>(crc);
  return body + 2;
}

UdpParseResult parse_udp_datagram(const std::uint8_t* data, std::size_t size, CanFrame& frame) {
  if (size < kUdpHeaderBytes + 2) return UdpParseResult::kTooShort;
  if (data[0] != 'r' || data[1] != 'g') return UdpParseResult::kBadMagic;
  if (data[2] != kUdpVersion) return UdpParseResult::kBadVersion;
  const std::uint8_t flags = data[3];
  if (flags & ~CanFrame::kKnownFlags) return UdpParseResult::kBadFlags;
  // bit-rate switch exists only on FD frames
  if ((flags & CanFrame::kBrs) && !(flags & CanFrame::kFd)) return UdpParseResult::kBadFlags;
  const std::uint32_t id = (std::uint32_t{data[4]} << 24) | (std::uint32_t{data[5]} << 16) |
                           (std::uint32_t{data[6]} << 8) | data[7];
  if (!valid_can_id(id, flags)) return UdpParseResult::kBadId;
  const std::uint8_t len = data[8];
  if (!valid_can_length(len, flags & CanFrame::kFd)) return UdpParseResult::kBadLength;
  if (size != kUdpHeaderBytes + len + 2u) return UdpParseResult::kBadLength;
  const std::uint16_t crc = static_cast<std::uint16_t>((data[size - 2] << 8) | data[size - 1]);
  if (crc != crc16_ccitt(data, size - 2)) return UdpParseResult::kBadCrc;
  frame = CanFrame{};
  frame.id = id;
  frame.flags = flags;
  frame.len = len;
  std::memcpy(frame.data.data(), data + kUdpHeaderBytes, len);
  return UdpParseResult::kOk;
}

const char* to_string(UdpParseResult r) {
  switch (r) {
    case UdpParseResult::kOk:
      return "ok";
    case UdpParseResult::kTooShort:
      return "too short";
    case UdpParseResult::kBadMagic:
      return "bad magic";
    case UdpParseResult::kBadVersion:
      return "unknown version";
    case UdpParseResult::kBadFlags:
      return "bad flags";
    case UdpParseResult::kBadId:
      return "id out of range";
    case UdpParseResult::kBadLength:
      return "bad length";
    case UdpParseResult::kBadCrc:
      return "CRC mismatch";
  }
  return "?";
}

}  // namespace rg::hw
