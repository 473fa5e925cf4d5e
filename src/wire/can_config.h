#pragma once
// What the CAN backend and the emulator need to know about the real robot's buses: ids, wire
// ranges, the arm drives' torque constants and transmissions, and the safety timings. Defaults
// match hw/README.md; the emulator must use the same config as the controller it talks to.

#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "core/joint_command.h"
#include "core/joint_layout.h"
#include "wire/gripper_codec.h"
#include "wire/hw_config.h"
#include "wire/mit_motor_codec.h"

namespace rg::hw {

// One arm joint's MIT drive. Motor angle = direction * transmission * (q - offset), so the joint
// sees torque direction * transmission * motor torque.
struct MotorConfig {
  std::uint32_t id = 1;  // CAN id of the driver (CAN_ID; byte 0 of its replies)
  DriveFirmware firmware = DriveFirmware::kUnset;  // never enabled while unset
  DriveFlash flash;                                // I_MAX, KT, GR, KD_MAX as flashed
  MotorRanges ranges;                              // from firmware and flash (motor_ranges())
  double transmission = 1.0;  // output shaft turns per joint turn (belt or linkage)
  double direction = 1.0;     // +1 or -1, the mounting sign
  double offset = 0.0;        // [rad] joint angle at the driver's zero
};

struct GripperConfig {
  BoardIds ids;  // fixed in the board's firmware (fdcan.h, dxl_control.cpp)
  GripperRanges ranges;
  bool wrist_bus = false;   // hw.board_wrist_bus: else the wrist slot is sent limp
  double state_hz = 199.1;  // hw.board_state_hz: the board's state timer (the emulator's)
  // eb563df boots silent (hw/README.md "Power-up"): dxl_main polls for a mode frame (id 80)
  // every mode_poll, then sets up its Dynamixels for `startup` before its state timer starts
  double mode_poll = 0.5;            // [s] dxl_main's HAL_Delay(500) wait loop
  double startup = kEb563dfStartup;  // [s] hw.board_startup (hw_config.h)
  double contact_force = 0.05;  // [N] fz above this reads as contact (sensors.contact_force_floor)
  JointTarget wrist_hold{0.0, 0.0, 3.0, 0.1, 0.0};  // bus 4 in use: the group's demo gains
};

struct CanConfig {
  std::array<MotorConfig, kArmJoints> motors;  // j1..j7, default ids 1..7
  std::uint32_t master_id = 0;                 // the id the drivers reply on
  GripperConfig gripper;

  double loop_hz = 300.0;           // read -> update -> write rate (the controller's)
  double watchdog_timeout = 0.010;  // [s] a device silent this long stops the robot
  double answer_timeout = 0.250;    // [s] per device during configure/activate/exit
  double arm_damping_kd = 2.0;      // [N m s/rad] joint damping of the safe stop
  double finger_damping_kd = 0.05;  // [N m s/rad]
  double damping_time = 0.5;        // [s] damping before exiting motor mode
  double activation_margin = 0.05;  // [rad] how far outside its limits a joint may start
};

// The field ranges a drive of `firmware` with `flash` uses (the other fields: the firmware's).
MotorRanges motor_ranges(DriveFirmware firmware, const DriveFlash& flash);

// From the scenario's hw.* keys, the controller's loop rate [Hz] (rates.controller_hz) and the
// fingertip force that reads as contact [N] (sensors.contact_force_floor). Throws ConfigError
// (naming the key) on a malformed hw.drive_firmware; a drive left unset stays kUnset.
CanConfig default_can_config(const HwConfig& hw, double loop_hz, double contact_force_floor);
// Throws ConfigError naming the hw.* key and the fix unless every drive is configured (the
// backend, the emulator and sim.wire_codecs call it before using a drive).
void check_can_config(const CanConfig& config);
// Throws ConfigError naming the first drive whose firmware applies no command in motor mode
// (applies_commands, drive_firmware.h): `run --backend=can` and CanBackend::activate() call it;
// hw-check, which only listens, does not.
void check_commandable(const CanConfig& config);

// [s] how long the controller waits for the board's first state frames after its mode frame:
// the poll and the start-up with half again as slack (the Dynamixel writes, a loaded host)
double board_startup_timeout(const CanConfig& config);

// "motor j3 (CAN id 3)" / "gripper board (CAN id 0x21)"; device kArmJoints is the gripper.
std::string device_name(const CanConfig& config, int device);

// Joint-space target of eq. (1) -> the driver's command, and the driver's reply -> joint space.
MotorCommand joint_to_motor(const JointTarget& t, const MotorConfig& m);
JointTarget motor_to_joint(const MotorCommand& c, const MotorConfig& m);
struct JointReading {
  double q = 0.0, qd = 0.0;  // [rad], [rad/s]
  double tau = 0.0;          // [N m] measured; NaN from a drive that sends a peak instead (08bfade)
  // 08bfade's fields (MotorReply): n * the largest i_q*KT*GR since the previous command [N m]
  // and v_max - v_ref [V]; NaN from the 6-byte versions
  double tau_peak = std::numeric_limits<double>::quiet_NaN();
  double voltage_margin = std::numeric_limits<double>::quiet_NaN();
};
JointReading reply_to_joint(const MotorReply& r, const MotorConfig& m);

// Whether a drive's reply torque field going from `last` to `now` [N m, shaft] is a wrap (the
// firmware packs without a clamp: +22 N m on a +-21.84 N m field reads -21.69) rather than a
// step. A wrap jumps by more than half the field and implies a true torque past its end that the
// drive can apply: the current loop follows i_q_des, which field_weaken() holds within +-I_MAX
// (bgkatz/motorcontrol, foc.c), so |torque| <= kCurrentOvershoot * I_MAX*KT*GR. A larger
// implied torque is a real step (a late command after the host stalled moves the setpoint on).
inline constexpr double kCurrentOvershoot = 1.1;
bool reply_torque_wrapped(double last, double now, const MotorConfig& m);
MotorReply joint_to_reply(const JointReading& j, const MotorConfig& m);

}  // namespace rg::hw
