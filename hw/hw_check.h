#pragma once
// `reflexgrasp hw-check`: before a run, ping every device once on its own bus and compare what it
// sends with what the configuration says it runs (each drive's reply length names its firmware
// layout; the board's two state frames must arrive as eb563df sends them). With two buses, a
// device heard on the other bus is a disagreement (the buses are swapped or joined). No drive is
// enabled; the board is sent its mode frame (eb563df does nothing without one) after a limp
// command, so its Dynamixels are powered and limp.

#include <functional>
#include <string>

#include "hw/bus_pair.h"
#include "hw/transport.h"
#include "wire/can_config.h"

namespace rg::hw {

struct HwCheckResult {
  std::string report;    // one line per device: id, layout and ranges as configured, as seen
  std::string mismatch;  // empty when every device agrees; else the first disagreement + fix
};

// Where it says what it waits for (the board's start-up, seconds after its mode frame).
using Progress = std::function<void(const std::string&)>;

// check_can_config() first (throws ConfigError when a drive is not configured). The board is
// sent a limp command and its mode frame first, as configure() does (hw/README.md "Power-up").
HwCheckResult hw_check(const BusPair& buses, const CanConfig& config,
                       const Progress& progress = {});
// One bus carries the drives and the board.
HwCheckResult hw_check(Transport& transport, const CanConfig& config,
                       const Progress& progress = {});

}  // namespace rg::hw
