#pragma once
// The versions of the MIT drives' public firmware (github.com/bgkatz/motorcontrol) whose CAN
// layouts differ, and what each puts on the wire (hw/README.md "MIT drive frames"). Facts from
// Core/Src/can.c (pack_reply, unpack_cmd, can_tx_init) and Core/Inc/can.h of each commit.

#include <cstdint>
#include <string>

#include "wire/quantize.h"

namespace rg::hw {

enum class DriveFirmware {
  kUnset,    // not configured: the drive is never enabled
  k90061ee,  // 6-byte reply; torque over the fixed T_MIN..T_MAX = -18..18 N m
  k63b3d11,  // 6-byte reply; torque over -I_MAX*KT*GR..I_MAX*KT*GR (flash)
  k08bfade,  // 7-byte reply (byte 6 bus voltage, 8 bits over 0..40 V); reply torque over
             // -(I_MAX+SENSE_BUFFER)*KT*GR.., SENSE_BUFFER = 0 in can.h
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
inline constexpr Range kBusVoltageRange{0.0, 40.0};  // [V] VB_MIN..VB_MAX, byte 6 of 08bfade

}  // namespace rg::hw
