#pragma once
// The versions of the MIT drives' public firmware (github.com/bgkatz/motorcontrol) whose CAN
// layouts differ, and what each puts on the wire (hw/README.md "MIT drive frames"). Facts from
// Core/Src/can.c (pack_reply, unpack_cmd, can_tx_init) and Core/Inc/can.h of each commit.

#include <cstdint>
#include <string>

#include "wire/quantize.h"

namespace rg::hw {

enum class DriveFirmware {
  kUnset,  // not configured: the drive is never enabled
  // 6-byte reply, torque = i_q_filt*KT*GR (measured); every range compiled in (can.h): torque
  // -18..18 N m, kd 0..5 whatever the flash says
  k90061ee,
  // 6-byte reply, torque = i_q_filt*KT*GR (measured); torque over -I_MAX*KT*GR..I_MAX*KT*GR,
  // kd over 0..KD_MAX, both from flash (user_config.h)
  k63b3d11,
  // 7-byte reply from can_tx_rx (stm32f4xx_it.c): the torque field is i_mag_max*KT*GR, the
  // largest i_q since the previous command (foc.c), byte 6 v_max - v_ref, the voltage margin
  // (8 bits over VB_MIN..VB_MAX = 0..40 V); reply torque over -(I_MAX+SENSE_BUFFER)*KT*GR..,
  // SENSE_BUFFER = 0 in can.h. The current head (3586419) sends the same.
  k08bfade,
};

// "08bfade" -> k08bfade; false for anything else.
bool parse_drive_firmware(const std::string& text, DriveFirmware& out);
const char* to_string(DriveFirmware f);
// Data length of the drive's replies: 6 or 7 (0 for kUnset).
int reply_length(DriveFirmware f);

// What one drive's flash holds that shapes its frames.
struct DriveFlash {
  double i_max = 0.0;   // [A] I_MAX
  double kt = 0.0;      // [N m/A] KT
  double gr = 0.0;      // GR
  double kd_max = 5.0;  // [N m s/rad] KD_MAX (setup menu key 'd')
};

// The command's and the reply's torque field ranges [N m] at the output shaft.
Range command_torque_range(DriveFirmware f, const DriveFlash& flash);
Range reply_torque_range(DriveFirmware f, const DriveFlash& flash);
// The command's kd range: 90061ee compiles KD_MAX = 5 in (can.h), later versions read it from
// flash.
Range kd_range(DriveFirmware f, const DriveFlash& flash);
inline constexpr double kFixedKdMax = 5.0;  // [N m s/rad] KD_MAX of can.h up to 90061ee
// [V] VB_MIN..VB_MAX: the range 08bfade packs byte 6 over (its v_max - v_ref)
inline constexpr Range kVoltageMarginRange{0.0, 40.0};
// Whether the drive applies the commands it receives in motor mode. 90061ee does not: its
// MOTOR_MODE case commutates with torque_control() and field_weaken() commented out
// (Core/Src/fsm.c:68-69), so i_q_des stays at the 0 of reset_foc (foc.c:159) and the motor is
// limp whatever it is sent; its replies are sent as usual.
inline bool applies_commands(DriveFirmware f) { return f != DriveFirmware::k90061ee; }
// Whether the reply's torque field is the measured torque (6-byte layouts) or a peak (08bfade).
inline bool replies_measured_torque(DriveFirmware f) { return f != DriveFirmware::k08bfade; }

}  // namespace rg::hw
