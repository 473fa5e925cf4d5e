// Fuzz target: the gripper board's frame decoders (src/wire/gripper_codec.*), both sides of the
// bus.
//
// Input: a CAN frame (can_frame_input.h). Properties:
//  - a rejected frame leaves the output untouched, and every frame is counted once;
//  - an accepted mode frame is FC or FD; an accepted command has every value finite and in its
//    range and encodes back to the bytes of its joint slots;
//  - an accepted joint-state or sensor frame has every value finite and in its range and, packed
//    again as the board packs it (float maths, truncated), keeps each 12/16-bit code or lands one
//    below (the firmware's float rounding); the ToF bytes come through unchanged.

#include "can_frame_input.h"
#include "fuzz_check.h"
#include "wire/gripper_codec.h"

namespace rg::fuzz {
namespace {

const hw::BoardIds kIds;

bool same_bytes(const hw::CanFrame& a, const hw::CanFrame& b, int from, int to) {
  for (int i = from; i < to; ++i) {
    if (a.data[i] != b.data[i]) return false;
  }
  return true;
}
// p16 v12 t12 at b (a joint-state slot)
bool slot_close(const std::uint8_t* want, const std::uint8_t* got) {
  auto p = [](const std::uint8_t* b) { return (b[0] << 8) | b[1]; };
  auto v = [](const std::uint8_t* b) { return (b[2] << 4) | (b[3] >> 4); };
  auto t = [](const std::uint8_t* b) { return ((b[3] & 0xF) << 8) | b[4]; };
  return same_or_one_below(p(want), p(got)) && same_or_one_below(v(want), v(got)) &&
         same_or_one_below(t(want), t(got));
}
// two 12-bit values in three bytes at b
bool pair_close(const std::uint8_t* want, const std::uint8_t* got) {
  std::uint32_t wa, wb, ga, gb;
  hw::unpack12x2(want, wa, wb);
  hw::unpack12x2(got, ga, gb);
  return same_or_one_below(static_cast<int>(wa), static_cast<int>(ga)) &&
         same_or_one_below(static_cast<int>(wb), static_cast<int>(gb));
}

void check_board_side(const hw::CanFrame& f, const hw::GripperRanges& r) {
  hw::DecodeStats stats;
  hw::BoardFrameKind kind = hw::BoardFrameKind::kMode;
  hw::BoardMode mode = hw::BoardMode::kPositionControl;
  hw::GripperCommand c{};
  for (auto& t : c) t.q_des = -1e300;  // a sentinel no decode yields
  JointTarget wrist{-1e300, 0, 0, 0, 0};
  const hw::DecodeResult result = hw::decode_board_frame(f, kIds, r, kind, mode, c, wrist, stats);
  RG_FUZZ_CHECK(stats.accepted + stats.rejected() == 1, "one frame, one count");
  if (result != hw::DecodeResult::kOk) {
    RG_FUZZ_CHECK(c[0].q_des == -1e300 && c[7].q_des == -1e300 && wrist.q_des == -1e300,
                  "a rejected frame leaves out alone");
    return;
  }
  RG_FUZZ_CHECK(f.fd() && !(f.flags & hw::CanFrame::kExtended), "FD frames, standard ids");
  if (kind == hw::BoardFrameKind::kMode) {
    RG_FUZZ_CHECK(f.id == kIds.mode && (f.data[7] == 0xFC || f.data[7] == 0xFD), "FC or FD");
    RG_FUZZ_CHECK(c[0].q_des == -1e300 && wrist.q_des == -1e300, "a mode frame sets no target");
    return;
  }
  const bool left = kind == hw::BoardFrameKind::kLeftCommand;
  RG_FUZZ_CHECK(f.id == (left ? kIds.left_command : kIds.right_command), "ours only");
  const int first = left ? 0 : kFingerJointsPerFinger;
  for (int j = first; j < first + kFingerJointsPerFinger; ++j) {
    const JointTarget& t = c[j];
    RG_FUZZ_CHECK(in_range(t.q_des, r.p) && in_range(t.qd_des, r.v) && in_range(t.kp, r.kp) &&
                      in_range(t.kd, r.kd) && in_range(t.tau_ff, r.t),
                  "command fields in range");
  }
  RG_FUZZ_CHECK(left == (c[kFingerJointsPerFinger].q_des == -1e300), "one finger per frame");
  RG_FUZZ_CHECK(left == (wrist.q_des == -1e300), "the wrist rides with the right finger");
  const auto back = hw::encode_gripper_command(kIds, c, left ? JointTarget{} : wrist, r);
  RG_FUZZ_CHECK(same_bytes(back[left ? 0 : 1], f, 0, left ? 32 : 40),
                "command decode -> encode is lossless");
}

void check_joints(const hw::CanFrame& f, const hw::GripperRanges& r) {
  hw::DecodeStats stats;
  hw::GripperJoints s;
  s.q[0] = -1e300;
  const hw::DecodeResult result = hw::decode_gripper_joints(f, kIds, r, s, stats);
  RG_FUZZ_CHECK(stats.accepted + stats.rejected() == 1, "one frame, one count");
  if (result != hw::DecodeResult::kOk) {
    RG_FUZZ_CHECK(s.q[0] == -1e300, "a rejected state leaves out alone");
    return;
  }
  RG_FUZZ_CHECK(f.id == kIds.joint_state && f.fd() && f.len >= 45, "ours only");
  for (int j = 0; j < kFingerJoints; ++j) {
    RG_FUZZ_CHECK(in_range(s.q[j], r.p) && in_range(s.qd[j], r.v) && in_range(s.tau[j], r.t),
                  "joint state in range");
  }
  RG_FUZZ_CHECK(in_range(s.wrist_q, r.p) && in_range(s.wrist_qd, r.v) && in_range(s.wrist_tau, r.t),
                "wrist state in range");
  const hw::CanFrame back = hw::encode_gripper_joints(kIds, s, r);
  for (int k = 0; k < hw::kBoardJoints; ++k) {
    RG_FUZZ_CHECK(slot_close(&f.data[5 * k], &back.data[5 * k]),
                  "state decode -> firmware encode keeps each code or the one below");
  }
}

void check_sensors(const hw::CanFrame& f, const hw::GripperRanges& r) {
  hw::DecodeStats stats;
  hw::GripperSensors s;
  s.palm_tof = 77;
  s.tip[0].force[0] = -1e300;
  const hw::DecodeResult result = hw::decode_gripper_sensors(f, kIds, r, s, stats);
  RG_FUZZ_CHECK(stats.accepted + stats.rejected() == 1, "one frame, one count");
  if (result != hw::DecodeResult::kOk) {
    RG_FUZZ_CHECK(s.palm_tof == 77 && s.tip[0].force[0] == -1e300, "rejected: out alone");
    return;
  }
  RG_FUZZ_CHECK(f.id == kIds.sensors && f.fd(), "ours only");
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const hw::Range angle{r.angle.min * kDeg, r.angle.max * kDeg};
  for (const auto& tip : s.tip) {
    RG_FUZZ_CHECK(in_range(tip.force[0], r.force_t) && in_range(tip.force[1], r.force_t) &&
                      in_range(tip.force[2], r.force_n),
                  "tip force in range");
    RG_FUZZ_CHECK(in_range(tip.theta, angle) && in_range(tip.phi, angle), "tip angles in range");
  }
  SensorFrame out;
  hw::apply_gripper_sensors(s, r, 0.05, out);
  for (int i = 0; i < kNumProximity; ++i) {
    RG_FUZZ_CHECK(std::isfinite(out.proximity[i]) && out.proximity[i] > 0 &&
                      out.proximity[i] <= r.tof_max_mm * 1e-3 + 1e-12,
                  "ToF within the sensor's range");
    if (!out.proximity_valid[i]) {
      RG_FUZZ_CHECK(out.proximity[i] == r.tof_max_mm * 1e-3, "no reading reads max range");
    }
  }
  const hw::CanFrame back = hw::encode_gripper_sensors(kIds, s, r);
  for (int t = 0; t < 2; ++t) {
    const std::uint8_t* w = &f.data[8 * t];
    const std::uint8_t* g = &back.data[8 * t];
    RG_FUZZ_CHECK(same_or_one_below(((w[0] & 0xF) << 8) | w[1], (g[0] << 8) | g[1]) &&
                      pair_close(w + 2, g + 2) && pair_close(w + 5, g + 5),
                  "sensor decode -> firmware encode keeps each code or the one below");
  }
  RG_FUZZ_CHECK(same_bytes(back, f, 16, 27), "ToF bytes pass through");
}

}  // namespace

int gripper_one_input(const std::uint8_t* data, std::size_t size) {
  const hw::CanFrame f = can_frame_of(data, size);
  const hw::GripperRanges r;
  check_board_side(f, r);
  check_joints(f, r);
  check_sensors(f, r);
  return 0;
}

}  // namespace rg::fuzz

RG_FUZZ_TARGET(rg::fuzz::gripper_one_input)
