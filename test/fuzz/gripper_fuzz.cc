// Fuzz target: the gripper board's frame decoders (hw/gripper_codec.*), both sides of the bus.
//
// Input: a CAN frame (can_frame_input.h). Properties:
//  - a rejected frame leaves the output untouched, and every frame is counted once;
//  - an accepted command or state has every value finite and in its range (ToF within the
//    sensor's range), and encodes back to the very bytes it was decoded from.

#include "can_frame_input.h"
#include "fuzz_check.h"
#include "hw/gripper_codec.h"

namespace rg::fuzz {
namespace {

constexpr std::uint32_t kCommandId = 0x20, kStateId = 0x21;

void check_board_side(const hw::CanFrame& f, const hw::GripperRanges& r) {
  hw::DecodeStats stats;
  hw::GripperFrameKind kind = hw::GripperFrameKind::kCommand;
  hw::GripperCommand c{};
  for (auto& t : c) t.q_des = -1e300;  // a sentinel no decode yields
  const hw::DecodeResult result = hw::decode_gripper_frame(f, kCommandId, r, kind, c, stats);
  RG_FUZZ_CHECK(stats.accepted + stats.rejected() == 1, "one frame, one count");
  if (result != hw::DecodeResult::kOk) {
    RG_FUZZ_CHECK(c[0].q_des == -1e300 && c[7].q_des == -1e300, "a rejected frame leaves out");
    return;
  }
  RG_FUZZ_CHECK(f.id == kCommandId && !(f.flags & hw::CanFrame::kExtended), "ours only");
  if (kind != hw::GripperFrameKind::kCommand) {
    RG_FUZZ_CHECK(same_payload(hw::encode_gripper_special(kCommandId, kind), f), "special");
    return;
  }
  RG_FUZZ_CHECK(f.fd() && f.len == 64, "a command is a 64-byte FD frame");
  for (const auto& t : c) {
    RG_FUZZ_CHECK(in_range(t.q_des, r.p) && in_range(t.qd_des, r.v) && in_range(t.kp, r.kp) &&
                      in_range(t.kd, r.kd) && in_range(t.tau_ff, r.t),
                  "command fields in range");
  }
  RG_FUZZ_CHECK(same_payload(hw::encode_gripper_command(kCommandId, c, r), f),
                "command decode -> encode is lossless");
}

void check_controller_side(const hw::CanFrame& f, const hw::GripperRanges& r) {
  hw::DecodeStats stats;
  hw::GripperState s;
  s.sequence = 77;
  s.q[0] = -1e300;
  const hw::DecodeResult result = hw::decode_gripper_state(f, kStateId, r, s, stats);
  RG_FUZZ_CHECK(stats.accepted + stats.rejected() == 1, "one frame, one count");
  if (result != hw::DecodeResult::kOk) {
    RG_FUZZ_CHECK(s.sequence == 77 && s.q[0] == -1e300, "a rejected state leaves out alone");
    return;
  }
  RG_FUZZ_CHECK(f.id == kStateId && f.fd() && f.len == 64, "ours only");
  for (int j = 0; j < kFingerJoints; ++j) {
    RG_FUZZ_CHECK(in_range(s.q[j], r.p) && in_range(s.qd[j], r.v) && in_range(s.tau[j], r.t),
                  "joint state in range");
  }
  for (const auto& tip : s.tip) {
    for (double x : tip.force) RG_FUZZ_CHECK(in_range(x, r.force), "tip force in range");
    RG_FUZZ_CHECK(in_range(tip.theta, r.theta) && in_range(tip.phi, r.phi), "tip location");
  }
  for (int i = 0; i < kNumProximity; ++i) {
    RG_FUZZ_CHECK(std::isfinite(s.proximity[i]) && s.proximity[i] >= 0 &&
                      s.proximity[i] <= r.tof_max_mm * 1e-3 + 1e-12,
                  "ToF within the sensor's range");
    if (!s.proximity_valid[i]) {
      RG_FUZZ_CHECK(s.proximity[i] == r.tof_max_mm * 1e-3, "no reading reads max range");
    }
  }
  RG_FUZZ_CHECK(same_payload(hw::encode_gripper_state(kStateId, s, r), f),
                "state decode -> encode is lossless");
}

}  // namespace

int gripper_one_input(const std::uint8_t* data, std::size_t size) {
  const hw::CanFrame f = can_frame_of(data, size);
  const hw::GripperRanges r;
  check_board_side(f, r);
  check_controller_side(f, r);
  return 0;
}

}  // namespace rg::fuzz

RG_FUZZ_TARGET(rg::fuzz::gripper_one_input)
