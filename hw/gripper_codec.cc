#include "hw/gripper_codec.h"

#include <algorithm>
#include <cmath>

#include "hw/mit_motor_codec.h"

namespace rg::hw {
namespace {

constexpr int kJointBytes = 8, kStateJointBytes = 5;
constexpr int kJointsAt = 2, kTipsAt = 42, kTofAt = 57, kFrameBytes = 64;
constexpr std::uint8_t kEnabled = 1 << 0, kTipValid0 = 1 << 1, kContact0 = 1 << 3;
constexpr std::uint8_t kReservedFlags = 0xE0;
constexpr std::uint8_t kEnableCode = 0xFC, kDisableCode = 0xFD;

void put_p16(std::uint32_t p, std::uint8_t* out) {
  out[0] = static_cast<std::uint8_t>(p >> 8);
  out[1] = static_cast<std::uint8_t>(p);
}
std::uint32_t get_p16(const std::uint8_t* in) { return (std::uint32_t{in[0]} << 8) | in[1]; }

// the ten fingertip fields in frame order: per tip fx, fy, fz, theta, phi
Range tip_range(const GripperRanges& r, int field) {
  return field < 3 ? r.force : field == 3 ? r.theta : r.phi;
}

}  // namespace

CanFrame encode_gripper_command(std::uint32_t id, const GripperCommand& c, const GripperRanges& r) {
  CanFrame f;
  f.id = id;
  f.flags = CanFrame::kFd | CanFrame::kBrs;
  f.len = kFrameBytes;
  for (int j = 0; j < kFingerJoints; ++j) {
    std::uint8_t* b = &f.data[j * kJointBytes];
    const JointTarget& t = c[j];
    put_p16(float_to_uint(t.q_des, r.p, kPositionBits), b);
    pack12x2(float_to_uint(t.qd_des, r.v, kFieldBits), float_to_uint(t.kp, r.kp, kFieldBits),
             b + 2);
    pack12x2(float_to_uint(t.kd, r.kd, kFieldBits), float_to_uint(t.tau_ff, r.t, kFieldBits),
             b + 5);
  }
  return f;
}

CanFrame encode_gripper_special(std::uint32_t id, GripperFrameKind kind) {
  CanFrame f;
  f.id = id;
  f.flags = CanFrame::kFd;
  fill_special_pattern(f, kind == GripperFrameKind::kEnable ? kEnableCode : kDisableCode);
  return f;
}

CanFrame encode_gripper_state(std::uint32_t id, const GripperState& s, const GripperRanges& r) {
  CanFrame f;
  f.id = id;
  f.flags = CanFrame::kFd | CanFrame::kBrs;
  f.len = kFrameBytes;
  f.data[0] = s.sequence;
  std::uint8_t flags = s.enabled ? kEnabled : 0;
  for (int t = 0; t < 2; ++t) {
    if (s.tip_valid[t]) flags |= kTipValid0 << t;
    if (s.tip[t].in_contact) flags |= kContact0 << t;
  }
  f.data[1] = flags;
  for (int j = 0; j < kFingerJoints; ++j) {
    std::uint8_t* b = &f.data[kJointsAt + j * kStateJointBytes];
    put_p16(float_to_uint(s.q[j], r.p, kPositionBits), b);
    pack12x2(float_to_uint(s.qd[j], r.v, kFieldBits), float_to_uint(s.tau[j], r.t, kFieldBits),
             b + 2);
  }
  std::uint32_t u[10];
  for (int t = 0; t < 2; ++t) {
    const FingertipContact& c = s.tip[t];
    const double v[5] = {c.force[0], c.force[1], c.force[2], c.theta, c.phi};
    for (int k = 0; k < 5; ++k) u[5 * t + k] = float_to_uint(v[k], tip_range(r, k), kFieldBits);
  }
  for (int k = 0; k < 5; ++k) pack12x2(u[2 * k], u[2 * k + 1], &f.data[kTipsAt + 3 * k]);
  for (int i = 0; i < kNumProximity; ++i) {
    const double mm = s.proximity[i] * 1e3;
    std::uint8_t code = kTofNoReading;
    if (s.proximity_valid[i] && std::isfinite(mm)) {
      // the sensor reports whole millimetres and saturates at its range
      code = static_cast<std::uint8_t>(std::lround(std::clamp(mm, 0.0, 1.0 * r.tof_max_mm)));
    }
    f.data[kTofAt + i] = code;
  }
  return f;
}

DecodeResult decode_gripper_frame(const CanFrame& f, std::uint32_t id, const GripperRanges& r,
                                  GripperFrameKind& kind, GripperCommand& out, DecodeStats& stats) {
  DecodeResult result = DecodeResult::kOk;
  std::uint8_t code = 0;
  if (f.id != id || (f.flags & CanFrame::kExtended)) {
    result = DecodeResult::kWrongId;
  } else if (f.len == 8 && is_special_pattern(f, code)) {
    if (code != kEnableCode && code != kDisableCode) result = DecodeResult::kOutOfRange;
  } else if (!f.fd() || f.len != kFrameBytes) {
    result = DecodeResult::kWrongLength;
  }
  if (!stats.record(result)) return result;
  if (f.len == 8) {
    kind = code == kEnableCode ? GripperFrameKind::kEnable : GripperFrameKind::kDisable;
    return result;
  }
  kind = GripperFrameKind::kCommand;
  for (int j = 0; j < kFingerJoints; ++j) {
    const std::uint8_t* b = &f.data[j * kJointBytes];
    std::uint32_t v, kp, kd, t;
    unpack12x2(b + 2, v, kp);
    unpack12x2(b + 5, kd, t);
    out[j] = {uint_to_float(get_p16(b), r.p, kPositionBits), uint_to_float(v, r.v, kFieldBits),
              uint_to_float(kp, r.kp, kFieldBits), uint_to_float(kd, r.kd, kFieldBits),
              uint_to_float(t, r.t, kFieldBits)};
  }
  return result;
}

DecodeResult decode_gripper_state(const CanFrame& f, std::uint32_t id, const GripperRanges& r,
                                  GripperState& out, DecodeStats& stats) {
  DecodeResult result = DecodeResult::kOk;
  if (f.id != id || (f.flags & CanFrame::kExtended)) {
    result = DecodeResult::kWrongId;
  } else if (!f.fd() || f.len != kFrameBytes) {
    result = DecodeResult::kWrongLength;
  } else if (f.data[1] & kReservedFlags) {
    result = DecodeResult::kOutOfRange;
  } else {
    for (int i = 0; i < kNumProximity; ++i) {
      const std::uint8_t code = f.data[kTofAt + i];
      if (code > r.tof_max_mm && code != kTofNoReading) result = DecodeResult::kOutOfRange;
    }
  }
  if (!stats.record(result)) return result;
  GripperState s;
  s.sequence = f.data[0];
  const std::uint8_t flags = f.data[1];
  s.enabled = flags & kEnabled;
  for (int j = 0; j < kFingerJoints; ++j) {
    const std::uint8_t* b = &f.data[kJointsAt + j * kStateJointBytes];
    std::uint32_t v, t;
    unpack12x2(b + 2, v, t);
    s.q[j] = uint_to_float(get_p16(b), r.p, kPositionBits);
    s.qd[j] = uint_to_float(v, r.v, kFieldBits);
    s.tau[j] = uint_to_float(t, r.t, kFieldBits);
  }
  std::uint32_t u[10];
  for (int k = 0; k < 5; ++k) unpack12x2(&f.data[kTipsAt + 3 * k], u[2 * k], u[2 * k + 1]);
  for (int t = 0; t < 2; ++t) {
    FingertipContact& c = s.tip[t];
    double v[5];
    for (int k = 0; k < 5; ++k) v[k] = uint_to_float(u[5 * t + k], tip_range(r, k), kFieldBits);
    c.force = {v[0], v[1], v[2]};
    c.theta = v[3];
    c.phi = v[4];
    c.in_contact = flags & (kContact0 << t);
    s.tip_valid[t] = flags & (kTipValid0 << t);
  }
  for (int i = 0; i < kNumProximity; ++i) {
    const std::uint8_t code = f.data[kTofAt + i];
    s.proximity_valid[i] = code != kTofNoReading;
    s.proximity[i] = (s.proximity_valid[i] ? code : r.tof_max_mm) * 1e-3;
  }
  out = s;
  return result;
}

GripperState gripper_state_of(const RobotState& state, const SensorFrame& sensors, bool enabled) {
  GripperState s;
  s.enabled = enabled;
  s.q = state.finger_q;
  s.qd = state.finger_qd;
  s.tau = state.finger_tau;
  s.tip = sensors.tip;
  s.tip_valid = sensors.tip_valid;
  s.proximity = sensors.proximity;
  s.proximity_valid = sensors.proximity_valid;
  return s;
}

void apply_gripper_state(const GripperState& s, RobotState& state, SensorFrame& sensors) {
  state.finger_q = s.q;
  state.finger_qd = s.qd;
  state.finger_tau = s.tau;
  sensors.tip = s.tip;
  sensors.tip_valid = s.tip_valid;
  sensors.proximity = s.proximity;
  sensors.proximity_valid = s.proximity_valid;
}

}  // namespace rg::hw
