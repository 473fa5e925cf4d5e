#include "wire/mit_motor_codec.h"

namespace rg::hw {
namespace {

constexpr std::uint8_t kEnterCode = 0xFC, kExitCode = 0xFD, kZeroCode = 0xFE;

}  // namespace

bool is_special_pattern(const CanFrame& f, std::uint8_t& code) {
  if (f.len != 8) return false;
  for (int i = 0; i < 7; ++i) {
    if (f.data[i] != 0xFF) return false;
  }
  code = f.data[7];
  return code == kEnterCode || code == kExitCode || code == kZeroCode;
}

void fill_special_pattern(CanFrame& f, std::uint8_t code) {
  f.len = 8;
  for (int i = 0; i < 7; ++i) f.data[i] = 0xFF;
  f.data[7] = code;
}

CanFrame encode_motor_command(std::uint32_t motor_id, const MotorCommand& c, const MotorRanges& r,
                              bool* guarded) {
  CanFrame f;
  f.id = motor_id;
  f.len = 8;
  const std::uint32_t p = float_to_uint(c.p, r.p, kPositionBits);
  f.data[0] = static_cast<std::uint8_t>(p >> 8);
  f.data[1] = static_cast<std::uint8_t>(p);
  pack12x2(float_to_uint(c.v, r.v, kFieldBits), float_to_uint(c.kp, r.kp, kFieldBits), &f.data[2]);
  pack12x2(float_to_uint(c.kd, r.kd, kFieldBits), float_to_uint(c.t, r.t, kFieldBits), &f.data[5]);
  // p, v, kp, kd at their maxima and t 3..1 codes below its own would read as enter, exit or
  // zero (stm32f4xx_it.c compares the bytes, not the fields): one code less kd is the least
  // change that leaves the pattern
  std::uint8_t code = 0;
  const bool special = is_special_pattern(f, code);
  if (special) f.data[6] = 0xEF;
  if (guarded) *guarded = special;
  return f;
}

CanFrame encode_motor_special(std::uint32_t motor_id, MotorFrameKind kind) {
  CanFrame f;
  f.id = motor_id;
  const std::uint8_t code = kind == MotorFrameKind::kEnter  ? kEnterCode
                            : kind == MotorFrameKind::kZero ? kZeroCode
                                                            : kExitCode;
  fill_special_pattern(f, code);
  return f;
}

CanFrame encode_motor_reply(std::uint32_t master_id, const MotorReply& reply,
                            const MotorRanges& r) {
  CanFrame f;
  f.id = master_id;
  f.len = static_cast<std::uint8_t>(r.reply_bytes == 7 ? 7 : 6);
  const int p = firmware_float_to_int(reply.p, r.p, kPositionBits);
  const int v = firmware_float_to_int(reply.v, r.v, kFieldBits);
  const int t =
      firmware_float_to_int(f.len == 7 ? reply.peak_torque : reply.torque, r.t_reply, kFieldBits);
  // the firmware's byte expressions on int, stored into uint8_t (so out of range wraps)
  f.data[0] = reply.id;
  f.data[1] = static_cast<std::uint8_t>(p >> 8);
  f.data[2] = static_cast<std::uint8_t>(p & 0xFF);
  f.data[3] = static_cast<std::uint8_t>(v >> 4);
  f.data[4] = static_cast<std::uint8_t>(((v & 0xF) << 4) + (t >> 8));
  f.data[5] = static_cast<std::uint8_t>(t & 0xFF);
  if (f.len == 7)
    f.data[6] = static_cast<std::uint8_t>(
        firmware_float_to_int(reply.voltage_margin, kVoltageMarginRange, 8));
  return f;
}

DecodeResult decode_motor_frame(const CanFrame& f, std::uint32_t motor_id, const MotorRanges& r,
                                MotorFrameKind& kind, MotorCommand& out, DecodeStats& stats) {
  DecodeResult result = DecodeResult::kOk;
  if (f.id != motor_id || (f.flags & CanFrame::kExtended)) {
    result = DecodeResult::kWrongId;
  } else if (f.fd() || f.len != 8) {
    result = DecodeResult::kWrongLength;
  }
  if (!stats.record(result)) return result;
  std::uint8_t code = 0;
  if (is_special_pattern(f, code)) {
    kind = code == kEnterCode  ? MotorFrameKind::kEnter
           : code == kExitCode ? MotorFrameKind::kExit
                               : MotorFrameKind::kZero;
    return DecodeResult::kOk;
  }
  kind = MotorFrameKind::kCommand;
  std::uint32_t v, kp, kd, t;
  out.p = uint_to_float((std::uint32_t{f.data[0]} << 8) | f.data[1], r.p, kPositionBits);
  unpack12x2(&f.data[2], v, kp);
  unpack12x2(&f.data[5], kd, t);
  out.v = uint_to_float(v, r.v, kFieldBits);
  out.kp = uint_to_float(kp, r.kp, kFieldBits);
  out.kd = uint_to_float(kd, r.kd, kFieldBits);
  out.t = uint_to_float(t, r.t, kFieldBits);
  return DecodeResult::kOk;
}

DecodeResult decode_motor_reply(const CanFrame& f, std::uint32_t master_id, int motor_id,
                                const MotorRanges& r, MotorReply& out, DecodeStats& stats) {
  DecodeResult result = DecodeResult::kOk;
  if (f.id != master_id || (f.flags & CanFrame::kExtended)) {
    result = DecodeResult::kWrongId;
  } else if (f.fd() || (f.len != 6 && f.len != 7)) {
    result = DecodeResult::kWrongLength;
  } else if (motor_id < 0 || f.data[0] != motor_id) {
    result = DecodeResult::kOutOfRange;
  }
  if (!stats.record(result)) return result;
  out.id = f.data[0];
  out.bytes = f.len;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::uint32_t v, t;
  out.p = uint_to_float((std::uint32_t{f.data[1]} << 8) | f.data[2], r.p, kPositionBits);
  unpack12x2(&f.data[3], v, t);
  out.v = uint_to_float(v, r.v, kFieldBits);
  const double field = uint_to_float(t, r.t_reply, kFieldBits);
  // named for what each version sends there (MotorReply)
  const bool peak = f.len == 7;
  out.torque = peak ? kNaN : field;
  out.peak_torque = peak ? field : kNaN;
  out.voltage_margin = peak ? uint_to_float(f.data[6], kVoltageMarginRange, 8) : kNaN;
  return DecodeResult::kOk;
}

}  // namespace rg::hw
