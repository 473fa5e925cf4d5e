#pragma once
// `reflexgrasp run --backend=can`: the run's loop on the real robot (or the emulator), with the
// real-time set-up and the end-of-run report that only hardware has.

#include <cstdio>
#include <string>

#include "scenario/scenario.h"

namespace rg::hw {

struct CanRunOptions {
  std::string transport;            // udp:HOST:PORT | can:IFACE
  std::string iface;                // SocketCAN interface (can0)
  std::string realtime = "ignore";  // enforce | ignore
};

// Runs the scenario's loop over CAN; returns the process exit code (1 when a fault stopped the
// robot). Throws rg::ConfigError for a bad bus, an absent device or a refused real-time set-up.
int run_on_can(const Scenario& scenario, const CanRunOptions& options, std::FILE* log);

}  // namespace rg::hw
