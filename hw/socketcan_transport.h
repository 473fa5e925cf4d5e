#pragma once
// SocketCAN raw socket on one interface (can0, vcan0): CAN 2.0 and CAN FD frames, non-blocking,
// kernel receive timestamps, id filters in the kernel, and the controller's error frames so that
// bus-off stops the loop. The only file besides its .cc that knows linux/can.h exists.

#include <cstdint>
#include <string>
#include <vector>

#include "hw/transport.h"

namespace rg::hw {

class SocketCanTransport final : public Transport {
 public:
  // Throws rg::ConfigError naming the interface and the fix when the kernel has no SocketCAN, the
  // interface is missing or down, or `need_fd` and the interface is not in FD mode.
  SocketCanTransport(const std::string& iface, bool need_fd);
  ~SocketCanTransport() override;
  SocketCanTransport(const SocketCanTransport&) = delete;
  SocketCanTransport& operator=(const SocketCanTransport&) = delete;

  void set_filter(const std::vector<std::uint32_t>& ids) override;
  Status send(const CanFrame& frame) override;
  RxResult receive(RxFrame& out) override;
  bool wait(double timeout) override;
  int poll_fd() const override { return fd_; }

 private:
  int fd_ = -1;
};

// The fix printed with every CAN open error.
std::string socketcan_fix(const std::string& iface);

}  // namespace rg::hw
