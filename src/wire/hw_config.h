#pragma once
// The `hw.*` keys: the real robot's devices as flashed. The wire layer turns them into its
// CanConfig (can_config.h); the scenario embeds them as its `hw` section, so neither the wire
// nor the CAN backend compiles against the scenario or the controller.

#include <array>
#include <string>

namespace rg {

// The real robot's devices as flashed (hw/README.md "Configuration"): the CAN backend, the emulator
// and sim.wire_codecs refuse to use a drive whose firmware version, I_MAX, KT or GR is not set.
struct HwConfig {
  std::string drive_firmware;           // j1..j7, comma-separated: 90061ee | 63b3d11 | 08bfade
  std::array<double, 7> drive_i_max{};  // [A] each drive's I_MAX (0: not configured)
  std::array<double, 7> drive_kt{};     // [N m/A] KT (0: not configured)
  std::array<double, 7> drive_gr{};     // GR, the drive's gearbox (0: not configured)
  std::array<double, 7> drive_kd_max = {5, 5, 5, 5, 5, 5, 5};  // [N m s/rad] KD_MAX in flash
  std::string board_firmware = "eb563df";                      // the gripper board's layout
  bool board_wrist_bus = false;   // Dynamixel bus 4 (the board's wrist roll) in use
  double board_state_hz = 199.1;  // [Hz] the board's state timer (TIM3, hw/README.md)
  double board_startup = 4.5;     // [s] its Dynamixel start-up after the mode frame (eb563df)
};

}  // namespace rg
