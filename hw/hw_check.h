#pragma once
// `reflexgrasp hw-check`: before a run, ping every device once and compare what it sends with
// what the configuration says it runs (each drive's reply length names its firmware layout; the
// board's two state frames must arrive as eb563df sends them). Nothing is enabled.

#include <string>

#include "hw/can_config.h"
#include "hw/transport.h"

namespace rg::hw {

struct HwCheckResult {
  std::string report;    // one line per device: id, layout and ranges as configured, as seen
  std::string mismatch;  // empty when every device agrees; else the first disagreement + fix
};

// check_can_config() first (throws ConfigError when a drive is not configured).
HwCheckResult hw_check(Transport& transport, const CanConfig& config);

}  // namespace rg::hw
