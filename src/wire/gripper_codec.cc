#include "wire/gripper_codec.h"

#include <algorithm>
#include <cmath>

#include "wire/mit_motor_codec.h"

namespace rg::hw {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSlotBytes = 8, kStateSlotBytes = 5;
constexpr int kBoardPerFinger = 4;
// the sensor frame's bytes past the ToF (pack_reply48_sens): palm FSRs, then phalanx 1..4
constexpr int kPalmFsrByte = 27, kPhalanxByte = 30;
// board finger slot k (MCP, PIP, DIP, abd) -> our finger joint index ([abd, MCP, PIP, DIP])
constexpr int kOurJoint[kBoardPerFinger] = {1, 2, 3, 0};
// joint-state slot -> (finger, board slot) (dxl_control.cpp currentPos order); 8 is the wrist
constexpr int kStateFinger[kBoardJoints - 1] = {0, 0, 0, 1, 1, 1, 0, 1};
constexpr int kStateSlot[kBoardJoints - 1] = {0, 1, 2, 0, 1, 2, 3, 3};

Range scaled(Range r, double s) { return {r.min * s, r.max * s}; }

void put_p16(std::uint32_t p, std::uint8_t* out) {
  out[0] = static_cast<std::uint8_t>(p >> 8);
  out[1] = static_cast<std::uint8_t>(p);
}
std::uint32_t get_p16(const std::uint8_t* in) { return (std::uint32_t{in[0]} << 8) | in[1]; }

// The board sends without bit-rate switch: its FDCAN1 is initialised FD_NO_BRS (fdcan.c), which
// overrides the BRS its transmit headers ask for; what we send switches to the 5 Mbit/s data
// phase its DBTP is set to (hw/README.md "What was read of the board's firmware").
enum class Sender { kController, kBoard };
CanFrame fd_frame(std::uint32_t id, Sender sender) {
  CanFrame f;
  f.id = id;
  f.flags = sender == Sender::kBoard ? CanFrame::kFd : CanFrame::kFd | CanFrame::kBrs;
  f.len = kBoardFrameBytes;
  return f;
}

// one joint in the MIT command layout, gains and torque times the board's scale
void put_command(const JointTarget& t, const GripperRanges& r, std::uint8_t* b) {
  put_p16(float_to_uint(t.q_des, r.p, kPositionBits), b);
  pack12x2(float_to_uint(t.qd_des, r.v, kFieldBits),
           float_to_uint(t.kp * r.scale, scaled(r.kp, r.scale), kFieldBits), b + 2);
  pack12x2(float_to_uint(t.kd * r.scale, scaled(r.kd, r.scale), kFieldBits),
           float_to_uint(t.tau_ff * r.scale, scaled(r.t, r.scale), kFieldBits), b + 5);
}
JointTarget get_command(const GripperRanges& r, const std::uint8_t* b) {
  std::uint32_t v, kp, kd, t;
  unpack12x2(b + 2, v, kp);
  unpack12x2(b + 5, kd, t);
  return {uint_to_float(get_p16(b), r.p, kPositionBits), uint_to_float(v, r.v, kFieldBits),
          uint_to_float(kp, scaled(r.kp, r.scale), kFieldBits) / r.scale,
          uint_to_float(kd, scaled(r.kd, r.scale), kFieldBits) / r.scale,
          uint_to_float(t, scaled(r.t, r.scale), kFieldBits) / r.scale};
}

// pack_reply48_joints: no clamping on the board, so this packs as its float maths does
void put_state(double q, double qd, double tau, const GripperRanges& r, std::uint8_t* b) {
  const int p = firmware_float_to_int(q, r.p, kPositionBits);
  const int v = firmware_float_to_int(qd, r.v, kFieldBits);
  const int t = firmware_float_to_int(tau * r.scale, scaled(r.t, r.scale), kFieldBits);
  b[0] = static_cast<std::uint8_t>(p >> 8);
  b[1] = static_cast<std::uint8_t>(p & 0xFF);
  b[2] = static_cast<std::uint8_t>(v >> 4);
  b[3] = static_cast<std::uint8_t>(((v & 0xF) << 4) + (t >> 8));
  b[4] = static_cast<std::uint8_t>(t & 0xFF);
}
void get_state(const GripperRanges& r, const std::uint8_t* b, double& q, double& qd, double& tau) {
  std::uint32_t v, t;
  unpack12x2(b + 2, v, t);
  q = uint_to_float(get_p16(b), r.p, kPositionBits);
  qd = uint_to_float(v, r.v, kFieldBits);
  tau = uint_to_float(t, scaled(r.t, r.scale), kFieldBits) / r.scale;
}

DecodeResult check_fd(const CanFrame& f, std::uint32_t id, int min_len) {
  if (f.id != id || (f.flags & CanFrame::kExtended)) return DecodeResult::kWrongId;
  if (!f.fd() || f.len < min_len) return DecodeResult::kWrongLength;
  return DecodeResult::kOk;
}

// a ToF byte -> [m] and validity: 0 is the sensor's "no reading", 255 nothing in range
bool tof_reading(std::uint8_t code, const GripperRanges& r, double& m) {
  const bool valid = code != kTofNoReading && code != kTofOutOfRange && code <= r.tof_max_mm;
  m = (valid ? code : r.tof_max_mm) * 1e-3;
  return valid;
}
std::uint8_t tof_code(double m, bool valid) {
  if (!valid || !std::isfinite(m)) return kTofOutOfRange;
  return static_cast<std::uint8_t>(std::clamp(std::lround(m * 1e3), 1L, 254L));
}

// the demo's pair rule: the mean when both are readings, else the one that is
void pair(std::uint8_t a, std::uint8_t b, const GripperRanges& r, double& m, bool& valid) {
  double ma, mb;
  const bool va = tof_reading(a, r, ma), vb = tof_reading(b, r, mb);
  valid = va || vb;
  m = va && vb ? 0.5 * (ma + mb) : va ? ma : vb ? mb : r.tof_max_mm * 1e-3;
}

}  // namespace

CanFrame encode_board_mode(const BoardIds& ids, BoardMode mode) {
  CanFrame f = fd_frame(ids.mode, Sender::kController);
  f.data[7] = static_cast<std::uint8_t>(mode);
  return f;
}

std::array<CanFrame, 2> encode_gripper_command(const BoardIds& ids, const GripperCommand& c,
                                               const JointTarget& wrist, const GripperRanges& r) {
  std::array<CanFrame, 2> out{fd_frame(ids.left_command, Sender::kController),
                              fd_frame(ids.right_command, Sender::kController)};
  for (int f = 0; f < 2; ++f) {
    for (int k = 0; k < kBoardPerFinger; ++k) {
      put_command(c[f * kFingerJointsPerFinger + kOurJoint[k]], r, &out[f].data[k * kSlotBytes]);
    }
  }
  put_command(wrist, r, &out[1].data[kBoardPerFinger * kSlotBytes]);
  return out;
}

CanFrame encode_gripper_joints(const BoardIds& ids, const GripperJoints& s,
                               const GripperRanges& r) {
  CanFrame f = fd_frame(ids.joint_state, Sender::kBoard);
  for (int k = 0; k < kBoardJoints - 1; ++k) {
    const int j = kStateFinger[k] * kFingerJointsPerFinger + kOurJoint[kStateSlot[k]];
    put_state(s.q[j], s.qd[j], s.tau[j], r, &f.data[k * kStateSlotBytes]);
  }
  put_state(s.wrist_q, s.wrist_qd, s.wrist_tau, r, &f.data[8 * kStateSlotBytes]);
  return f;
}

CanFrame encode_gripper_sensors(const BoardIds& ids, const GripperSensors& s,
                                const GripperRanges& r) {
  CanFrame f = fd_frame(ids.sensors, Sender::kBoard);
  for (int t = 0; t < 2; ++t) {
    const FingertipContact& c = s.tip[t];
    // the board clamps these before packing (pack_reply48_sens)
    auto code = [&](double x, Range range) {
      return static_cast<std::uint32_t>(
          firmware_float_to_int(std::clamp(x, range.min, range.max), range, kFieldBits));
    };
    const std::uint32_t fx = code(c.force[0], r.force_t), fy = code(c.force[1], r.force_t);
    const std::uint32_t fz = code(c.force[2], r.force_n);
    const std::uint32_t th = code(c.theta * 180.0 / kPi, r.angle);
    const std::uint32_t ph = code(c.phi * 180.0 / kPi, r.angle);
    std::uint8_t* b = &f.data[8 * t];
    b[0] = static_cast<std::uint8_t>(fx >> 8);
    b[1] = static_cast<std::uint8_t>(fx & 0xFF);
    pack12x2(fy, fz, b + 2);
    pack12x2(th, ph, b + 5);
  }
  for (int t = 0; t < 2; ++t) {
    for (int k = 0; k < 5; ++k) f.data[16 + 5 * t + k] = s.tof[t][k];
  }
  f.data[26] = s.palm_tof;
  // a ToF byte then two 12-bit FSRs per sensor, the palm's ToF being byte 26 (pack_reply48_sens)
  pack12x2(s.palm_fsr[0], s.palm_fsr[1], &f.data[kPalmFsrByte]);
  for (int k = 0; k < 4; ++k) {
    std::uint8_t* b = &f.data[kPhalanxByte + 4 * k];
    b[0] = s.phalanx_tof[k];
    pack12x2(s.phalanx_fsr[k][0], s.phalanx_fsr[k][1], b + 1);
  }
  return f;
}

DecodeResult decode_board_frame(const CanFrame& f, const BoardIds& ids, const GripperRanges& r,
                                BoardFrameKind& kind, BoardMode& mode, GripperCommand& out,
                                JointTarget& wrist, DecodeStats& stats) {
  DecodeResult result = DecodeResult::kWrongId;
  if (f.id == ids.mode) {
    result = check_fd(f, ids.mode, 8);
    if (result == DecodeResult::kOk && f.data[7] != 0xFC && f.data[7] != 0xFD) {
      result = DecodeResult::kOutOfRange;
    }
  } else if (f.id == ids.left_command) {
    result = check_fd(f, ids.left_command, kBoardPerFinger * kSlotBytes);
  } else if (f.id == ids.right_command) {
    result = check_fd(f, ids.right_command, (kBoardPerFinger + 1) * kSlotBytes);
  }
  if (!stats.record(result)) return result;
  if (f.id == ids.mode) {
    kind = BoardFrameKind::kMode;
    mode = static_cast<BoardMode>(f.data[7]);
    return result;
  }
  const int finger = f.id == ids.left_command ? 0 : 1;
  kind = finger == 0 ? BoardFrameKind::kLeftCommand : BoardFrameKind::kRightCommand;
  for (int k = 0; k < kBoardPerFinger; ++k) {
    out[finger * kFingerJointsPerFinger + kOurJoint[k]] = get_command(r, &f.data[k * kSlotBytes]);
  }
  if (finger == 1) wrist = get_command(r, &f.data[kBoardPerFinger * kSlotBytes]);
  return result;
}

DecodeResult decode_gripper_joints(const CanFrame& f, const BoardIds& ids, const GripperRanges& r,
                                   GripperJoints& out, DecodeStats& stats) {
  const DecodeResult result = check_fd(f, ids.joint_state, kBoardJoints * kStateSlotBytes);
  if (!stats.record(result)) return result;
  for (int k = 0; k < kBoardJoints - 1; ++k) {
    const int j = kStateFinger[k] * kFingerJointsPerFinger + kOurJoint[kStateSlot[k]];
    get_state(r, &f.data[k * kStateSlotBytes], out.q[j], out.qd[j], out.tau[j]);
  }
  get_state(r, &f.data[8 * kStateSlotBytes], out.wrist_q, out.wrist_qd, out.wrist_tau);
  return result;
}

DecodeResult decode_gripper_sensors(const CanFrame& f, const BoardIds& ids, const GripperRanges& r,
                                    GripperSensors& out, DecodeStats& stats) {
  const DecodeResult result = check_fd(f, ids.sensors, 27);
  if (!stats.record(result)) return result;
  for (int t = 0; t < 2; ++t) {
    const std::uint8_t* b = &f.data[8 * t];
    std::uint32_t fy, fz, th, ph;
    const std::uint32_t fx = ((std::uint32_t{b[0]} & 0xF) << 8) | b[1];
    unpack12x2(b + 2, fy, fz);
    unpack12x2(b + 5, th, ph);
    FingertipContact& c = out.tip[t];
    c.force = {uint_to_float(fx, r.force_t, kFieldBits), uint_to_float(fy, r.force_t, kFieldBits),
               uint_to_float(fz, r.force_n, kFieldBits)};
    c.theta = uint_to_float(th, r.angle, kFieldBits) * kPi / 180.0;
    c.phi = uint_to_float(ph, r.angle, kFieldBits) * kPi / 180.0;
    for (int k = 0; k < 5; ++k) out.tof[t][k] = f.data[16 + 5 * t + k];
  }
  out.palm_tof = f.data[26];
  if (f.len >= kPhalanxByte + 16) {
    std::uint32_t a, b;
    unpack12x2(&f.data[kPalmFsrByte], a, b);
    out.palm_fsr = {static_cast<std::uint16_t>(a), static_cast<std::uint16_t>(b)};
    for (int k = 0; k < 4; ++k) {
      const std::uint8_t* p = &f.data[kPhalanxByte + 4 * k];
      out.phalanx_tof[k] = p[0];
      unpack12x2(p + 1, a, b);
      out.phalanx_fsr[k] = {static_cast<std::uint16_t>(a), static_cast<std::uint16_t>(b)};
    }
  }
  return result;
}

void apply_gripper_sensors(const GripperSensors& s, const GripperRanges& r, double contact_force,
                           SensorFrame& out) {
  for (int t = 0; t < 2; ++t) {
    out.tip[t] = s.tip[t];
    out.tip[t].in_contact = s.tip[t].force[2] > contact_force;
    out.tip_valid[t] = true;  // the board sends no validity; a dead sensor reads constant
  }
  const int fwd[2] = {kFwdL, kFwdR}, in[2] = {kInL, kInR}, outward[2] = {kOutL, kOutR};
  for (int t = 0; t < 2; ++t) {
    const auto& raw = s.tof[t];
    pair(raw[0], raw[2], r, out.proximity[fwd[t]], out.proximity_valid[fwd[t]]);
    pair(raw[1], raw[3], r, out.proximity[in[t]], out.proximity_valid[in[t]]);
    pair(raw[4], raw[4], r, out.proximity[outward[t]], out.proximity_valid[outward[t]]);
  }
  pair(s.palm_tof, s.palm_tof, r, out.proximity[kPalm], out.proximity_valid[kPalm]);
  // the raw extras, with eb563df's phalanx-1 quirk (dxl_control.cpp: its handler writes palm[1..2],
  // never phal1[1..2]): the palm FSRs are the palm's or phalanx 1's, whichever came last, and
  // phalanx 1's own FSR bytes (31..33) are always 0, so they are not a reading
  SensorExtras& x = out.extras;
  x.present = true;
  x.palm_fsr = {s.palm_fsr[0], s.palm_fsr[1]};
  x.palm_fsr_may_be_phalanx1 = true;
  for (int k = 0; k < 4; ++k) {
    x.phalanx_tof[k] = s.phalanx_tof[k];
    x.phalanx_fsr[k] = {s.phalanx_fsr[k][0], s.phalanx_fsr[k][1]};
  }
  x.phalanx_fsr[0] = {-1, -1};
}

GripperSensors gripper_sensors_of(const SensorFrame& f) {
  GripperSensors s;
  const int fwd[2] = {kFwdL, kFwdR}, in[2] = {kInL, kInR}, outward[2] = {kOutL, kOutR};
  for (int t = 0; t < 2; ++t) {
    s.tip[t] = f.tip[t];
    const std::uint8_t cf = tof_code(f.proximity[fwd[t]], f.proximity_valid[fwd[t]]);
    const std::uint8_t ci = tof_code(f.proximity[in[t]], f.proximity_valid[in[t]]);
    s.tof[t] = {cf, ci, cf, ci, tof_code(f.proximity[outward[t]], f.proximity_valid[outward[t]])};
  }
  s.palm_tof = tof_code(f.proximity[kPalm], f.proximity_valid[kPalm]);
  return s;
}

}  // namespace rg::hw
