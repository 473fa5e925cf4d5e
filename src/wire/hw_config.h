#pragma once
// The `hw.*` keys: the real robot's devices as flashed. The wire layer turns them into its
// CanConfig (can_config.h); the scenario embeds them as its `hw` section, so neither the wire
// nor the CAN backend compiles against the scenario or the controller.

#include <array>
#include <string>

namespace rg {

// [s] eb563df's start-up after its mode frame, before its state timer starts: the HAL_Delays of
// Dynamixel_Startup_Routine (startup_dxl.cpp:36-235, 4.5 s for its nine Dynamixels) plus the
// 200 ms HAL_Delay of each of the two EEPROM writes it makes per Dynamixel, SetRetDelTime and
// SetControlMode (XM430_bus.cpp:358, 375): 4.5 + 9 x 2 x 0.2 = 8.1 s
inline constexpr double kEb563dfStartup = 4.5 + 9 * 2 * 0.2;

// The real robot's devices as flashed (hw/README.md "Configuration"): the CAN backend, the emulator
// and sim.wire_codecs refuse to use a drive whose firmware version, I_MAX, KT or GR is not set.
struct HwConfig {
  std::string drive_firmware;           // j1..j7, comma-separated: 90061ee | 63b3d11 | 08bfade
  std::array<double, 7> drive_i_max{};  // [A] each drive's I_MAX (0: not configured)
  std::array<double, 7> drive_kt{};     // [N m/A] KT (0: not configured)
  std::array<double, 7> drive_gr{};     // GR, the drive's gearbox (0: not configured)
  std::array<double, 7> drive_kd_max = {5, 5, 5, 5, 5, 5, 5};  // [N m s/rad] KD_MAX in flash
  std::string board_firmware = "eb563df";                      // the gripper board's layout
  bool board_wrist_bus = false;            // Dynamixel bus 4 (the board's wrist roll) in use
  double board_state_hz = 199.1;           // [Hz] the board's state timer (TIM3, hw/README.md)
  double board_startup = kEb563dfStartup;  // [s] its start-up after the mode frame
};

}  // namespace rg
