#pragma once
// Turns the command line's bus choice into transports: `--iface can0` (SocketCAN) or
// `--transport udp:HOST:PORT` (HOST numeric IPv4; `udp+resolve:HOST:PORT` looks a name up) or
// `--transport can:IFACE` for the arm's bus, and the same as `--board-iface` /
// `--board-transport` for the gripper board's own bus (hw/README.md "Buses and ids"). Without a
// board bus, or with the arm's spelled again, one transport carries both. Throws rg::ConfigError
// naming the option and the fix.

#include <memory>
#include <string>

#include "hw/transport.h"

namespace rg::hw {

enum class BusSide {
  kController,  // reflexgrasp run --backend=can: connects to the robot
  kRobot,       // reflexgrasp emulate: plays the motor drivers and the gripper board
};

// What a bus carries: a SocketCAN interface must be in FD mode when the board is on it.
enum class BusRole { kArmAndBoard, kArm, kBoard };

std::unique_ptr<Transport> open_transport(const std::string& transport, const std::string& iface,
                                          BusSide side, BusRole role = BusRole::kArmAndBoard);

struct BusOptions {
  std::string transport, iface;              // --transport / --iface: the arm drives' bus
  std::string board_transport, board_iface;  // --board-transport / --board-iface
};

struct OpenBuses {
  std::unique_ptr<Transport> arm;
  std::unique_ptr<Transport> board;  // null: the arm's bus carries the board too
};

OpenBuses open_buses(const BusOptions& options, BusSide side);

}  // namespace rg::hw
