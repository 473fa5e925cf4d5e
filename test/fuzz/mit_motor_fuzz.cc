// Fuzz target: the MIT motor frame decoders (src/wire/mit_motor_codec.*), both sides of the bus.
//
// Input: a CAN frame (can_frame_input.h). Properties, for the ranges of hw/README.md ("MIT drive
// frames") and the widened kd range src/wire/can_config.cc uses:
//  - a rejected frame leaves the output untouched, and every frame is counted once;
//  - an accepted command or reply has every field finite and in range; a command encodes back
//    to the very bytes it was decoded from (decoding loses nothing the wire carries); a reply,
//    packed again as the drive packs it (float maths, truncated), lands on each field's code or
//    the one below (the firmware's float rounding, e.g. t exactly +21.84 N m -> 4094), and
//    keeps byte 0 and the bus-voltage byte.

#include <cmath>
#include <string>

#include "can_frame_input.h"
#include "fuzz_check.h"
#include "wire/mit_motor_codec.h"

namespace rg::fuzz {
namespace {

constexpr std::uint32_t kMotorId = 1, kMasterId = 0;

struct ReplyCodes {
  int p, v, t;
};
ReplyCodes reply_codes(const hw::CanFrame& f) {
  return {(f.data[1] << 8) | f.data[2], (f.data[3] << 4) | (f.data[4] >> 4),
          ((f.data[4] & 0xF) << 8) | f.data[5]};
}

void check_driver_side(const hw::CanFrame& f, const hw::MotorRanges& r) {
  hw::DecodeStats stats;
  hw::MotorFrameKind kind = hw::MotorFrameKind::kExit;
  hw::MotorCommand c{-1e300, -1e300, -1e300, -1e300, -1e300};  // a sentinel no decode yields
  const hw::DecodeResult result = hw::decode_motor_frame(f, kMotorId, r, kind, c, stats);
  RG_FUZZ_CHECK(stats.accepted + stats.rejected() == 1, "one frame, one count");
  RG_FUZZ_CHECK((result == hw::DecodeResult::kOk) == (stats.accepted == 1), "stats match");
  if (result != hw::DecodeResult::kOk || kind != hw::MotorFrameKind::kCommand) {
    RG_FUZZ_CHECK(c.p == -1e300 && c.t == -1e300, "a rejected or special frame leaves out alone");
  }
  if (result != hw::DecodeResult::kOk) return;
  RG_FUZZ_CHECK(f.id == kMotorId && f.len == 8 && !f.fd(), "accepted only what is addressed");
  if (kind != hw::MotorFrameKind::kCommand) {
    RG_FUZZ_CHECK(same_payload(hw::encode_motor_special(kMotorId, kind), f), "special frame");
    return;
  }
  RG_FUZZ_CHECK(in_range(c.p, r.p) && in_range(c.v, r.v) && in_range(c.kp, r.kp) &&
                    in_range(c.kd, r.kd) && in_range(c.t, r.t),
                "command fields in range");
  RG_FUZZ_CHECK(same_payload(hw::encode_motor_command(kMotorId, c, r), f),
                "command decode -> encode is lossless");
}

void check_controller_side(const hw::CanFrame& f, const hw::MotorRanges& r) {
  hw::DecodeStats stats;
  hw::MotorReply reply{7, -1e300, -1e300, -1e300};
  const int named = hw::motor_reply_id(f);
  RG_FUZZ_CHECK(named >= -1 && named <= 255, "a reply names a byte or nothing");
  const hw::DecodeResult result =
      hw::decode_motor_reply(f, kMasterId, static_cast<int>(kMotorId), r, reply, stats);
  RG_FUZZ_CHECK(stats.accepted + stats.rejected() == 1, "one frame, one count");
  if (result != hw::DecodeResult::kOk) {
    RG_FUZZ_CHECK(reply.id == 7 && reply.p == -1e300, "a rejected reply leaves out alone");
    return;
  }
  RG_FUZZ_CHECK(f.id == kMasterId && (f.len == 6 || f.len == 7) && f.data[0] == kMotorId,
                "ours only");
  RG_FUZZ_CHECK(reply.bytes == f.len, "the length it came with");
  RG_FUZZ_CHECK(
      in_range(reply.p, r.p) && in_range(reply.v, r.v) && in_range(reply.torque_field(), r.t_reply),
      "reply fields in range");
  // each field named for what its length carries: a measured torque (6) or a peak and a margin
  RG_FUZZ_CHECK(f.len == 7 ? std::isnan(reply.torque) &&
                                 in_range(reply.voltage_margin, hw::kVoltageMarginRange)
                           : std::isnan(reply.peak_torque) && std::isnan(reply.voltage_margin),
                "reply fields named by length");
  hw::MotorRanges same_length = r;
  same_length.reply_bytes = f.len;
  const hw::CanFrame back = hw::encode_motor_reply(kMasterId, reply, same_length);
  RG_FUZZ_CHECK(back.len == f.len && back.data[0] == f.data[0], "id byte and length kept");
  RG_FUZZ_CHECK(f.len == 6 || back.data[6] == f.data[6], "voltage margin kept");
  const ReplyCodes want = reply_codes(f), got = reply_codes(back);
  RG_FUZZ_CHECK(same_or_one_below(want.p, got.p) && same_or_one_below(want.v, got.v) &&
                    same_or_one_below(want.t, got.t),
                "reply decode -> firmware encode keeps each code or the one below");
}

}  // namespace

int mit_motor_one_input(const std::uint8_t* data, std::size_t size) {
  const hw::CanFrame f = can_frame_of(data, size);
  // the defaults, and a lab drive (08bfade, 7-byte replies, +-21.84 N m) with kd widened to 12
  hw::MotorRanges lab;
  lab.kd = {0.0, 12.0};
  lab.t = lab.t_reply = {-static_cast<double>(21.84f), static_cast<double>(21.84f)};
  lab.reply_bytes = 7;
  for (const hw::MotorRanges& r : {hw::MotorRanges{}, lab}) {
    check_driver_side(f, r);
    check_controller_side(f, r);
  }
  return 0;
}

}  // namespace rg::fuzz

RG_FUZZ_TARGET(rg::fuzz::mit_motor_one_input)
