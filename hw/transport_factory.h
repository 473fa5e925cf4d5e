#pragma once
// Turns the command line's bus choice into a transport: `--iface can0` (SocketCAN) or
// `--transport udp:HOST:PORT` (HOST numeric IPv4; `udp+resolve:HOST:PORT` looks a name up) or
// `--transport can:IFACE`. Throws rg::ConfigError naming the option and the fix.

#include <memory>
#include <string>

#include "hw/transport.h"

namespace rg::hw {

enum class BusSide {
  kController,  // reflexgrasp run --backend=can: connects to the robot
  kRobot,       // reflexgrasp emulate: plays the motor drivers and the gripper board
};

std::unique_ptr<Transport> open_transport(const std::string& transport, const std::string& iface,
                                          BusSide side);

}  // namespace rg::hw
