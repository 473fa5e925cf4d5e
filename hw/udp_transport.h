#pragma once
// CAN frames tunnelled through UDP (framing in udp_framing.h), for machines whose kernel has no
// SocketCAN and for running the emulator in another process or on another host. The robot side
// (the emulator) binds HOST:PORT and answers whoever sent it the last valid frame; the controller
// side connects to HOST:PORT. The id filter runs in software.

#include <netinet/in.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hw/transport.h"

namespace rg::hw {

class UdpTransport final : public Transport {
 public:
  enum class Role { kConnect, kBind };

  // Throws rg::ConfigError naming `udp:HOST:PORT` and the fix. Port 0 with kBind picks a free
  // port (see local_port()). HOST is a numeric IPv4 address unless `resolve_names`
  // (`--transport udp+resolve:HOST:PORT`) lets the system resolver look a name up.
  UdpTransport(const std::string& host, int port, Role role, bool resolve_names = false);
  ~UdpTransport() override;
  UdpTransport(const UdpTransport&) = delete;
  UdpTransport& operator=(const UdpTransport&) = delete;

  void set_filter(const std::vector<std::uint32_t>& ids) override;
  Status send(const CanFrame& frame) override;
  // the datagram with one data bit flipped after its CRC: the receiver rejects it as corrupt
  Status send_corrupted(const CanFrame& frame) override;
  RxResult receive(RxFrame& out) override;
  bool wait(double timeout) override;
  int poll_fd() const override { return fd_; }

  int local_port() const;

 private:
  int fd_ = -1;
  Role role_;
  sockaddr_in peer_{};
  bool has_peer_ = false;
  bool corrupt_next_ = false;  // set only inside send_corrupted()
  std::vector<std::uint32_t> filter_;
};

}  // namespace rg::hw
