#include "wire/can_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace rg::hw {

MotorRanges motor_ranges(DriveFirmware firmware, const DriveFlash& flash) {
  MotorRanges r;
  r.kd = {0.0, flash.kd_max};
  if (firmware == DriveFirmware::kUnset) return r;  // placeholder ranges; never on the wire
  r.kd = kd_range(firmware, flash);
  r.t = command_torque_range(firmware, flash);
  r.t_reply = reply_torque_range(firmware, flash);
  r.reply_bytes = reply_length(firmware);
  return r;
}

CanConfig default_can_config(const HwConfig& hw, double loop_hz, double contact_force_floor) {
  CanConfig c;
  // "08bfade,08bfade,..." -> one version per drive; empty leaves every drive unset
  std::vector<std::string> names;
  std::stringstream in(hw.drive_firmware);
  for (std::string item; std::getline(in, item, ',');) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    names.push_back(item);
  }
  if (!hw.drive_firmware.empty() && names.size() != kArmJoints) {
    throw ConfigError("hw.drive_firmware: expected 7 comma-separated versions (j1..j7), got " +
                      std::to_string(names.size()) + "; fix: e.g. 08bfade repeated 7 times");
  }
  for (int i = 0; i < kArmJoints; ++i) {
    MotorConfig& m = c.motors[i];
    m.id = static_cast<std::uint32_t>(i + 1);
    if (!names.empty() && !parse_drive_firmware(names[i], m.firmware)) {
      throw ConfigError("hw.drive_firmware: j" + std::to_string(i + 1) + " '" +
                        printable(names[i]) + "' is not a known version; fix: one of 90061ee, " +
                        "63b3d11, 08bfade (hw/README.md)");
    }
    m.flash = {hw.drive_i_max[i], hw.drive_kt[i], hw.drive_gr[i], hw.drive_kd_max[i]};
    m.ranges = motor_ranges(m.firmware, m.flash);
  }
  c.loop_hz = loop_hz;
  c.gripper.wrist_bus = hw.board_wrist_bus;
  c.gripper.state_hz = hw.board_state_hz;
  c.gripper.startup = hw.board_startup;
  c.gripper.contact_force = contact_force_floor;
  return c;
}

void check_can_config(const CanConfig& config) {
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config.motors[i];
    // appended, not "j" + to_string: GCC 12 warns falsely (-Wrestrict) on that operator+
    std::string j = "j";
    j += std::to_string(i + 1);
    if (m.firmware == DriveFirmware::kUnset) {
      throw ConfigError("hw.drive_firmware: drive " + j + " (CAN id " + std::to_string(m.id) +
                        ") has no firmware version configured, so it is not enabled; fix: set "
                        "hw.drive_firmware to the 7 drives' versions (90061ee|63b3d11|08bfade) "
                        "and hw.drive_i_max, hw.drive_kt, hw.drive_gr as in their flash "
                        "(hw/README.md)");
    }
    // 90061ee compiles its kd range in (can.h KD_MAX 5): any other value would scale every kd
    if (m.firmware == DriveFirmware::k90061ee && m.flash.kd_max != kFixedKdMax) {
      char buf[360];
      std::snprintf(buf, sizeof(buf),
                    "hw.drive_kd_max: drive %s runs 90061ee, whose kd range is fixed at 0..5 N m "
                    "s/rad (KD_MAX in its can.h, not in flash), not 0..%g; fix: set %s's "
                    "hw.drive_kd_max to 5, or flash 63b3d11 or later and set KD_MAX in its setup "
                    "menu (hw/README.md \"Bring-up\")",
                    j.c_str(), m.flash.kd_max, j.c_str());
      throw ConfigError(buf);
    }
    const bool needs_flash = m.firmware != DriveFirmware::k90061ee;
    const char* missing = !(m.flash.kd_max > 0)                 ? "hw.drive_kd_max"
                          : needs_flash && !(m.flash.i_max > 0) ? "hw.drive_i_max"
                          : needs_flash && !(m.flash.kt > 0)    ? "hw.drive_kt"
                          : needs_flash && !(m.flash.gr > 0)    ? "hw.drive_gr"
                                                                : nullptr;
    if (missing) {
      throw ConfigError(std::string(missing) + ": drive " + j +
                        " is not configured (0), so it is not enabled; fix: set it to the "
                        "value in the drive's flash (serial setup menu, hw/README.md)");
    }
  }
}

void check_commandable(const CanConfig& config) {
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config.motors[i];
    if (applies_commands(m.firmware)) continue;
    std::string j = "j";
    j += std::to_string(i + 1);
    throw ConfigError("hw.drive_firmware: drive " + j + " (CAN id " + std::to_string(m.id) +
                      ") runs " + to_string(m.firmware) +
                      ", whose motor mode applies no command (torque_control and field_weaken "
                      "are commented out in its Core/Src/fsm.c), so the joint would stay limp; "
                      "fix: flash 63b3d11 or later (hw-check can still read it)");
  }
}

double board_startup_timeout(const CanConfig& config) {
  const GripperConfig& g = config.gripper;
  return config.answer_timeout + 1.5 * (g.mode_poll + g.startup);
}

std::string device_name(const CanConfig& config, int device) {
  char buf[64];
  if (device < kArmJoints) {
    std::snprintf(buf, sizeof(buf), "motor j%d (CAN id %u)", device + 1,
                  static_cast<unsigned>(config.motors[device].id));
  } else {
    std::snprintf(buf, sizeof(buf), "gripper board (CAN id %u)",
                  static_cast<unsigned>(config.gripper.ids.joint_state));
  }
  return buf;
}

MotorCommand joint_to_motor(const JointTarget& t, const MotorConfig& m) {
  const double n = m.direction * m.transmission;
  // kp, kd scale with n^2: tau_joint = n tau_motor and (p_des - p) = n (q_des - q)
  return {n * (t.q_des - m.offset), n * t.qd_des, t.kp / (n * n), t.kd / (n * n), t.tau_ff / n};
}

JointTarget motor_to_joint(const MotorCommand& c, const MotorConfig& m) {
  const double n = m.direction * m.transmission;
  return {c.p / n + m.offset, c.v / n, c.kp * n * n, c.kd * n * n, c.t * n};
}

JointReading reply_to_joint(const MotorReply& r, const MotorConfig& m) {
  const double n = m.direction * m.transmission;
  // only what the drive measures is a torque (NaN stays NaN: 08bfade sends a peak)
  return {r.p / n + m.offset, r.v / n, r.torque * n, r.peak_torque * n, r.voltage_margin};
}

MotorReply joint_to_reply(const JointReading& j, const MotorConfig& m) {
  const double n = m.direction * m.transmission;
  MotorReply r;
  r.id = static_cast<std::uint8_t>(m.id);
  r.p = n * (j.q - m.offset);
  r.v = n * j.qd;
  r.torque = j.tau / n;
  // without a peak of its own (the simulation has the applied torque only) the torque stands in
  r.peak_torque = (std::isfinite(j.tau_peak) ? j.tau_peak : j.tau) / n;
  r.voltage_margin = std::isfinite(j.voltage_margin) ? j.voltage_margin : 0.0;
  r.bytes = m.ranges.reply_bytes;
  return r;
}

bool reply_torque_wrapped(double last, double now, const MotorConfig& m) {
  const Range& field = m.ranges.t_reply;
  const double span = field.max - field.min;
  if (!(std::abs(now - last) > 0.5 * span)) return false;
  // past the top the reading lands low (now < last), past the bottom high
  const double implied = now < last ? now + span : now - span;
  const double reachable = kCurrentOvershoot * m.flash.i_max * m.flash.kt * m.flash.gr;
  return std::abs(implied) <= reachable;
}

}  // namespace rg::hw
