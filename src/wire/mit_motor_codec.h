#pragma once
// The MIT drives' CAN protocol as github.com/bgkatz/motorcontrol defines it (hw/README.md): CAN
// 2.0 frames in the drive's units (output shaft: rad, rad/s, N m). Pure functions.
//
//   command, id = drive id, 8 bytes: p16 v12 kp12 kd12 t12 (Core/Src/can.c unpack_cmd)
//     [0]=p[15:8] [1]=p[7:0] [2]=v[11:4] [3]=v[3:0]<<4|kp[11:8] [4]=kp[7:0] [5]=kd[11:4]
//     [6]=kd[3:0]<<4|t[11:8] [7]=t[7:0]
//   reply, id = master id, 6 or 7 bytes (pack_reply; drive_firmware.h): [0]=drive id [1..2]=p16
//     [3]=v[11:4] [4]=v[3:0]<<4|t[11:8] [5]=t[7:0] ([6]=v_max - v_ref, 08bfade on; MotorReply)
//   special, id = drive id: FF x7 FC enter motor mode, ...FD exit, ...FE zero (stm32f4xx_it.c)

#include <cstdint>
#include <limits>

#include "wire/can_frame.h"
#include "wire/decode_stats.h"
#include "wire/drive_firmware.h"
#include "wire/quantize.h"

namespace rg::hw {

// Per-drive field ranges (the firmware's P_MIN.., from flash; can_config.cc sets t, t_reply
// and kd from the configured version and flash).
struct MotorRanges {
  Range p{-12.5, 12.5};        // [rad]
  Range v{-65.0, 65.0};        // [rad/s]
  Range kp{0.0, 500.0};        // [N m/rad]
  Range kd{0.0, 5.0};          // [N m s/rad]
  Range t{-18.0, 18.0};        // [N m] command torque
  Range t_reply{-18.0, 18.0};  // [N m] reply torque
  int reply_bytes = 6;         // 6 or 7 (drive_firmware.h)
};

inline constexpr int kPositionBits = 16;
inline constexpr int kFieldBits = 12;

struct MotorCommand {
  double p = 0.0, v = 0.0, kp = 0.0, kd = 0.0, t = 0.0;
};

// What bytes 4..6 carry depends on the version (hw/README.md "MIT drive frames"): the 12-bit
// field is i_q_filt*KT*GR, the measured torque, in a 6-byte reply (90061ee, 63b3d11:
// stm32f4xx_it.c CAN1_RX0_IRQHandler), and i_mag_max*KT*GR, the largest i_q since the previous
// command, in a 7-byte one (08bfade on: can_tx_rx), whose byte 6 is v_max - v_ref.
struct MotorReply {
  std::uint8_t id = 0;      // the replying motor's id (byte 0)
  double p = 0.0, v = 0.0;  // [rad], [rad/s] output shaft
  double torque = 0.0;      // [N m] measured (6-byte replies); NaN in a 7-byte reply
  double peak_torque = std::numeric_limits<double>::quiet_NaN();     // [N m] 7-byte replies
  double voltage_margin = std::numeric_limits<double>::quiet_NaN();  // [V] 7-byte replies
  int bytes = 6;                                                     // data length it came with
  // the 12-bit field as sent, whichever it is (wrap detection, hw-check)
  double torque_field() const { return bytes == 7 ? peak_torque : torque; }
};

enum class MotorFrameKind { kCommand, kEnter, kExit, kZero };

// Never one of the special frames: a command whose fields encode to FF x7 FC..FE has its kd
// lowered by one code (byte 6 becomes EF), and `guarded` (if given) is set.
CanFrame encode_motor_command(std::uint32_t motor_id, const MotorCommand& c, const MotorRanges& r,
                              bool* guarded = nullptr);
CanFrame encode_motor_special(std::uint32_t motor_id, MotorFrameKind kind);  // not kCommand
// As the drive packs it: its float maths truncated to int with no clamping, so a value past its
// range wraps (13 rad reads as -12.0; the controller detects that by continuity).
CanFrame encode_motor_reply(std::uint32_t master_id, const MotorReply& reply, const MotorRanges& r);

// The driver's side: a frame to `motor_id` is a special frame or a command (`out`).
DecodeResult decode_motor_frame(const CanFrame& f, std::uint32_t motor_id, const MotorRanges& r,
                                MotorFrameKind& kind, MotorCommand& out, DecodeStats& stats);
// The motor id a reply names (byte 0), or -1: the controller picks that motor's ranges with it.
inline int motor_reply_id(const CanFrame& f) { return f.len >= 1 ? f.data[0] : -1; }
// The controller's side: a reply on `master_id` from `motor_id` (-1: not one of ours, rejected
// as out of range), 6 or 7 bytes whatever the configured version (hw-check compares).
DecodeResult decode_motor_reply(const CanFrame& f, std::uint32_t master_id, int motor_id,
                                const MotorRanges& r, MotorReply& out, DecodeStats& stats);

// The 8-byte special-frame pattern (FF x7, then the code), shared with the gripper board.
bool is_special_pattern(const CanFrame& f, std::uint8_t& code);
void fill_special_pattern(CanFrame& f, std::uint8_t code);

}  // namespace rg::hw
