// Fuzz target: the UDP transport's datagram parser (hw/udp_framing.*).
//
// Input: one received datagram. Properties:
//  - a rejected datagram leaves the frame untouched;
//  - an accepted one is a valid CAN frame and encodes back to exactly the datagram received;
//  - any valid frame built from the same bytes survives encode -> parse unchanged.

#include <cstring>

#include "can_frame_input.h"
#include "fuzz_check.h"
#include "hw/udp_framing.h"

namespace rg::fuzz {

int udp_framing_one_input(const std::uint8_t* data, std::size_t size) {
  hw::CanFrame frame;
  frame.id = 0xDEAD;
  const hw::UdpParseResult result = hw::parse_udp_datagram(data, size, frame);
  RG_FUZZ_CHECK(hw::to_string(result)[0] != '?', "every result has a name");
  if (result != hw::UdpParseResult::kOk) {
    RG_FUZZ_CHECK(frame.id == 0xDEAD && frame.len == 0, "a rejected datagram leaves the frame");
  } else {
    RG_FUZZ_CHECK(hw::valid_can_id(frame.id, frame.flags), "id fits its format");
    RG_FUZZ_CHECK(hw::valid_can_length(frame.len, frame.fd()), "length is a CAN length");
    RG_FUZZ_CHECK(!(frame.flags & ~hw::CanFrame::kKnownFlags), "only known flags");
    std::uint8_t out[hw::kUdpMaxDatagram];
    const std::size_t n = hw::encode_udp_datagram(frame, out);
    RG_FUZZ_CHECK(n == size && std::memcmp(out, data, n) == 0, "parse -> encode is lossless");
  }

  // the sending side: a valid frame made of these bytes goes through the wire unchanged
  hw::CanFrame sent = can_frame_of(data, size);
  sent.flags &= hw::CanFrame::kKnownFlags;
  if (!sent.fd()) sent.flags &= static_cast<std::uint8_t>(~hw::CanFrame::kBrs);
  if (!hw::valid_can_id(sent.id, sent.flags) || !hw::valid_can_length(sent.len, sent.fd())) {
    return 0;
  }
  std::memset(sent.data.data() + sent.len, 0, sent.data.size() - sent.len);
  std::uint8_t wire[hw::kUdpMaxDatagram];
  const std::size_t n = hw::encode_udp_datagram(sent, wire);
  hw::CanFrame received;
  RG_FUZZ_CHECK(hw::parse_udp_datagram(wire, n, received) == hw::UdpParseResult::kOk,
                "an encoded valid frame parses");
  RG_FUZZ_CHECK(
      received.id == sent.id && received.flags == sent.flags && same_payload(received, sent),
      "encode -> parse is lossless");
  return 0;
}

}  // namespace rg::fuzz

RG_FUZZ_TARGET(rg::fuzz::udp_framing_one_input)
