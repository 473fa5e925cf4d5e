#include "app/commands.h"

namespace rg::app {

std::array<CLI::Option*, 4> add_bus_options(CLI::App* cmd, const BusFields& fields, BusSide side,
                                            const std::string& prefix) {
  const bool robot = side == BusSide::kRobot;
  const std::string udp = robot ? "udp:HOST:PORT to listen on" : "udp:HOST:PORT of the emulator";
  const std::string example = robot ? "vcan" : "can";
  return {
      cmd->add_option("--transport", *fields.transport,
                      prefix + udp +
                          ", HOST a numeric IPv4 address (udp+resolve:NAME:PORT looks a name "
                          "up), or can:IFACE"),
      cmd->add_option("--iface", *fields.iface,
                      prefix + "SocketCAN interface, e.g. " + example + "0"),
      cmd->add_option("--board-transport", *fields.board_transport,
                      prefix + "the gripper board's own bus, udp:HOST:PORT or can:IFACE (default: "
                               "the drives' bus)"),
      cmd->add_option(
          "--board-iface", *fields.board_iface,
          prefix + "the gripper board's own SocketCAN interface, e.g. " + example + "1"),
  };
}

}  // namespace rg::app
