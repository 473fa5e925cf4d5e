#include "hw/transport_factory.h"

#include <cstdlib>

#include "core/error.h"
#include "hw/socketcan_transport.h"
#include "hw/udp_transport.h"

namespace rg::hw {

std::unique_ptr<Transport> open_transport(const std::string& transport, const std::string& iface,
                                          BusSide side) {
  if (!transport.empty() && !iface.empty()) {
    throw ConfigError("--transport and --iface both given; choose one");
  }
  // the gripper board speaks CAN FD, so the bus must be in FD mode
  if (!iface.empty()) return std::make_unique<SocketCanTransport>(iface, true);
  if (transport.empty()) {
    throw ConfigError("no bus given: use --iface can0 (SocketCAN) or --transport udp:HOST:PORT");
  }
  if (transport.rfind("can:", 0) == 0) {
    return std::make_unique<SocketCanTransport>(transport.substr(4), true);
  }
  const std::string usage = "--transport '" + transport +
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
    throw ConfigError("--transport '" + transport + "': port must be 1..65535");
  }
  return std::make_unique<UdpTransport>(
      host, static_cast<int>(port),
      side == BusSide::kRobot ? UdpTransport::Role::kBind : UdpTransport::Role::kConnect,
      resolve_names);
}

}  // namespace rg::hw
