#pragma once
// The MIT Mini Cheetah motor protocol (public `motorcontrol` firmware; DESIGN.md §11,
// hw/README.md): CAN 2.0 frames in the motor's own units (output shaft: rad, rad/s, N m, A). Pure
// functions.
//
//   command, id = motor id, 8 bytes: p16 v12 kp12 kd12 t12
//     [0]=p[15:8] [1]=p[7:0] [2]=v[11:4] [3]=v[3:0]<<4|kp[11:8] [4]=kp[7:0] [5]=kd[11:4]
//     [6]=kd[3:0]<<4|t[11:8] [7]=t[7:0]
//   reply, id = master id, 6 bytes: [0]=motor id [1..2]=p16 [3]=v[11:4] [4]=v[3:0]<<4|i[11:8]
//     [5]=i[7:0]
//   special, id = motor id: FF FF FF FF FF FF FF FC enter motor mode, ...FD exit, ...FE zero.

#include <cstdint>

#include "hw/can_frame.h"
#include "hw/decode_stats.h"
#include "hw/quantize.h"

namespace rg::hw {

// Per-motor field ranges; defaults of DESIGN.md §11. i is the reply's phase current [A].
struct MotorRanges {
  Range p{-12.5, 12.5};  // [rad]
  Range v{-65.0, 65.0};  // [rad/s]
  Range kp{0.0, 500.0};  // [N m/rad]
  Range kd{0.0, 5.0};    // [N m s/rad]
  Range t{-18.0, 18.0};  // [N m]
  Range i{-40.0, 40.0};  // [A]
};

inline constexpr int kPositionBits = 16;
inline constexpr int kFieldBits = 12;

struct MotorCommand {
  double p = 0.0, v = 0.0, kp = 0.0, kd = 0.0, t = 0.0;
};

struct MotorReply {
  std::uint8_t id = 0;  // the replying motor's id (byte 0)
  double p = 0.0, v = 0.0, i = 0.0;
};

enum class MotorFrameKind { kCommand, kEnter, kExit, kZero };

CanFrame encode_motor_command(std::uint32_t motor_id, const MotorCommand& c, const MotorRanges& r);
CanFrame encode_motor_special(std::uint32_t motor_id, MotorFrameKind kind);  // not kCommand
CanFrame encode_motor_reply(std::uint32_t master_id, const MotorReply& reply, const MotorRanges& r);

// The driver's side: a frame to `motor_id` is a special frame or a command (`out`).
DecodeResult decode_motor_frame(const CanFrame& f, std::uint32_t motor_id, const MotorRanges& r,
                                MotorFrameKind& kind, MotorCommand& out, DecodeStats& stats);
// The motor id a reply names (byte 0), or -1: the controller picks that motor's ranges with it.
inline int motor_reply_id(const CanFrame& f) { return f.len >= 1 ? f.data[0] : -1; }
// The controller's side: a reply on `master_id` from `motor_id` (-1: not one of ours, rejected
// as out of range).
DecodeResult decode_motor_reply(const CanFrame& f, std::uint32_t master_id, int motor_id,
                                const MotorRanges& r, MotorReply& out, DecodeStats& stats);

// The 8-byte special-frame pattern (FF x7, then the code), shared with the gripper board.
bool is_special_pattern(const CanFrame& f, std::uint8_t& code);
void fill_special_pattern(CanFrame& f, std::uint8_t code);

}  // namespace rg::hw
