#pragma once
// The one small interface every bus sits behind: non-blocking send and receive of CAN frames with
// receive timestamps, an id filter, and a wait for readability. Implementations: SocketCAN raw
// sockets (socketcan_transport.h) and CAN frames in UDP datagrams (udp_transport.h). Opening may
// throw rg::ConfigError; send/receive never throw.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/status.h"
#include "wire/can_frame.h"

namespace rg::hw {

enum class RxResult {
  kFrame,  // `out` holds a frame
  kEmpty,  // nothing pending
  kError,  // the bus or socket failed (bus-off, peer gone): error() says what
};

struct TransportStats {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t filtered = 0;    // dropped by the id filter (UDP filters in software)
  std::uint64_t rejected = 0;    // corrupt datagrams / malformed kernel frames
  std::uint64_t bus_errors = 0;  // controller error frames that were not fatal
  std::uint64_t send_errors = 0;
};

class Transport {
 public:
  virtual ~Transport() = default;

  // Only frames with one of these ids are received; empty receives everything. Configure time.
  virtual void set_filter(const std::vector<std::uint32_t>& ids) = 0;
  // Queues one frame without blocking; kError (and error()) when the bus refuses it.
  virtual Status send(const CanFrame& frame) = 0;
  // One pending frame, without blocking.
  virtual RxResult receive(RxFrame& out) = 0;
  // Blocks until a frame may be pending or `timeout` [s] passes; true when readable.
  virtual bool wait(double timeout) = 0;
  // The descriptor wait() polls, or -1: lets one thread wait on two buses (bus_pair.h).
  virtual int poll_fd() const { return -1; }
  // Fault injection (the emulator): sends `frame` so that the receiver's integrity check fails, as
  // a frame hit by noise on the wire. kError where the transport cannot do that (on SocketCAN
  // the controller hardware computes the CRC).
  virtual Status send_corrupted(const CanFrame& frame) {
    (void)frame;
    error_ = name_ + ": cannot send a corrupted frame on this transport";
    ++stats_.send_errors;
    return Status::kError;
  }

  const std::string& name() const { return name_; }    // "can0", "udp:127.0.0.1:5000"
  const std::string& error() const { return error_; }  // the last failure, with the name
  const TransportStats& stats() const { return stats_; }

 protected:
  explicit Transport(std::string name) : name_(std::move(name)) {}
  std::string name_;
  std::string error_;
  TransportStats stats_;
};

}  // namespace rg::hw
