#include "hw/transport_factory.h"

#include <cstdlib>

#include "core/error.h"
#include "hw/socketcan_transport.h"
#include "hw/udp_transport.h"

namespace rg::hw {
namespace {

std::unique_ptr<Transport> open_one(const std::string& transport, const std::string& iface,
                                    BusSide side, BusRole role, const std::string& transport_opt,
                                    const std::string& iface_opt) {
  if (!transport.empty() && !iface.empty()) {
    throw ConfigError(transport_opt + " and " + iface_opt + " both given; choose one");
  }
  // the gripper board speaks CAN FD, so a bus it is on must be in FD mode
  const bool need_fd = role != BusRole::kArm;
  if (!iface.empty()) return std::make_unique<SocketCanTransport>(iface, need_fd);
  if (transport.empty()) {
    throw ConfigError("no bus given: use --iface can0 (SocketCAN) or --transport udp:HOST:PORT");
  }
  if (transport.rfind("can:", 0) == 0) {
    return std::make_unique<SocketCanTransport>(transport.substr(4), need_fd);
  }
  const std::string usage = transport_opt + " '" + transport +
                            "': expected udp:HOST:PORT (e.g. udp:127.0.0.1:5000) or can:IFACE";
  // udp+resolve: a host name goes through the system resolver (udp_transport.h)
  const bool resolve_names = transport.rfind("udp+resolve:", 0) == 0;
  if (transport.rfind("udp:", 0) != 0 && !resolve_names) throw ConfigError(usage);
  const std::string rest = transport.substr(resolve_names ? 12 : 4);
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size()) {
    throw ConfigError(usage);
  }
  const std::string host = rest.substr(0, colon), port_text = rest.substr(colon + 1);
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (*end != '\0' || port < 1 || port > 65535) {
    throw ConfigError(transport_opt + " '" + transport + "': port must be 1..65535");
  }
  return std::make_unique<UdpTransport>(
      host, static_cast<int>(port),
      side == BusSide::kRobot ? UdpTransport::Role::kBind : UdpTransport::Role::kConnect,
      resolve_names);
}

}  // namespace

std::unique_ptr<Transport> open_transport(const std::string& transport, const std::string& iface,
                                          BusSide side, BusRole role) {
  return open_one(transport, iface, side, role, "--transport", "--iface");
}

OpenBuses open_buses(const BusOptions& o, BusSide side) {
  const bool own_board = !o.board_transport.empty() || !o.board_iface.empty();
  // the arm's bus named again is that bus: two sockets on one UDP port would steal each other's
  // replies, two on one interface would each see the other's frames
  const bool same = own_board && o.board_transport == o.transport && o.board_iface == o.iface;
  OpenBuses buses;
  if (own_board && !same && !o.board_transport.empty() && !o.board_iface.empty()) {
    throw ConfigError("--board-transport and --board-iface both given; choose one");
  }
  buses.arm = open_transport(o.transport, o.iface, side,
                             own_board && !same ? BusRole::kArm : BusRole::kArmAndBoard);
  if (own_board && !same) {
    buses.board = open_one(o.board_transport, o.board_iface, side, BusRole::kBoard,
                           "--board-transport", "--board-iface");
  }
  return buses;
}

}  // namespace rg::hw
