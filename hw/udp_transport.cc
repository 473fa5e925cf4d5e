#include "hw/udp_transport.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "hw/socket_io.h"
#include "hw/udp_framing.h"

namespace rg::hw {
namespace {

// A numeric IPv4 address, or (only when `resolve_names`, i.e. `udp+resolve:`) a name looked up
// through the system resolver: a name silently sent to whatever a resolver answers (DNS, a
// search domain) could drive another machine's robot.
sockaddr_in resolve(const std::string& name, const std::string& host, int port,
                    bool resolve_names) {
  if (port < 0 || port > 65535) {
    throw ConfigError(name + ": port " + std::to_string(port) + " out of range (0..65535)");
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    if (!resolve_names) {
      throw ConfigError(name + ": '" + printable(host) +
                        "' is not a numeric IPv4 address (a.b.c.d); fix: give one, e.g. " +
                        "udp:127.0.0.1:" + std::to_string(port) +
                        ", or write udp+resolve:" + printable(host) + ":" + std::to_string(port) +
                        " to look the name up through the system resolver");
    }
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* res = nullptr;
    const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &res);
    if (rc != 0 || res == nullptr) {
      throw ConfigError(name + ": cannot resolve host '" + printable(host) + "' (" +
                        gai_strerror(rc) + "); use an IPv4 address such as 127.0.0.1");
    }
    std::memcpy(&addr, res->ai_addr, sizeof(addr));
    freeaddrinfo(res);
  }
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  return addr;
}

}  // namespace

UdpTransport::UdpTransport(const std::string& host, int port, Role role, bool resolve_names)
    : Transport(std::string(resolve_names ? "udp+resolve:" : "udp:") + host + ":" +
                std::to_string(port)),
      role_(role) {
  const sockaddr_in addr = resolve(name_, host, port, resolve_names);
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw ConfigError(errno_text(name_ + ": socket"));
  enable_rx_timestamps(fd_);
  const auto* sa = reinterpret_cast<const sockaddr*>(&addr);
  if (role == Role::kBind) {
    if (bind(fd_, sa, sizeof(addr)) != 0) {
      const std::string why = errno_text(name_ + ": bind");
      close(fd_);
      throw ConfigError(why +
                        "; is another emulator using the port? choose another with "
                        "--transport udp:HOST:PORT");
    }
  } else {
    if (connect(fd_, sa, sizeof(addr)) != 0) {
      const std::string why = errno_text(name_ + ": connect");
      close(fd_);
      throw ConfigError(why + "; check HOST:PORT of `reflexgrasp emulate --transport`");
    }
    peer_ = addr;
    has_peer_ = true;
  }
}

UdpTransport::~UdpTransport() {
  if (fd_ >= 0) close(fd_);
}

int UdpTransport::local_port() const {
  sockaddr_in addr{};
  socklen_t len = sizeof(addr);
  getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  return ntohs(addr.sin_port);
}

void UdpTransport::set_filter(const std::vector<std::uint32_t>& ids) { filter_ = ids; }

Status UdpTransport::send(const CanFrame& frame) {
  if (!valid_can_id(frame.id, frame.flags) || !valid_can_length(frame.len, frame.fd())) {
    error_ = name_ + ": refusing to send a malformed frame (id or length)";
    ++stats_.send_errors;
    return Status::kError;
  }
  // the robot side has nobody to talk to until a controller has sent a frame
  if (!has_peer_) return Status::kOk;
  std::uint8_t buf[kUdpMaxDatagram];
  const std::size_t n = encode_udp_datagram(frame, buf);
  if (corrupt_next_)
    buf[kUdpHeaderBytes] ^= 0x01;  // first data byte (or the CRC of an empty frame)
  const ssize_t rc = role_ == Role::kConnect
                         ? ::send(fd_, buf, n, MSG_DONTWAIT)
                         : sendto(fd_, buf, n, MSG_DONTWAIT,
                                  reinterpret_cast<const sockaddr*>(&peer_), sizeof(peer_));
  if (rc != static_cast<ssize_t>(n)) {
    error_ = rc < 0 ? errno_text(name_ + ": send") : name_ + ": short send";
    if (errno == ECONNREFUSED) error_ += " (is `reflexgrasp emulate` running?)";
    ++stats_.send_errors;
    return Status::kError;
  }
  ++stats_.sent;
  return Status::kOk;
}

Status UdpTransport::send_corrupted(const CanFrame& frame) {
  corrupt_next_ = true;
  const Status s = send(frame);
  corrupt_next_ = false;
  return s;
}

RxResult UdpTransport::receive(RxFrame& out) {
  std::uint8_t buf[kUdpMaxDatagram + 1];
  for (;;) {
    sockaddr_in from{};
    double stamp = 0.0;
    const ssize_t n = receive_stamped(fd_, buf, sizeof(buf), stamp,
                                      role_ == Role::kBind ? &from : nullptr, sizeof(from));
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return RxResult::kEmpty;
      if (role_ == Role::kBind && errno == ECONNREFUSED) continue;  // an old peer went away
      error_ = errno_text(name_ + ": receive");
      if (errno == ECONNREFUSED) error_ += " (is `reflexgrasp emulate` running?)";
      return RxResult::kError;
    }
    CanFrame frame;
    if (parse_udp_datagram(buf, static_cast<std::size_t>(n), frame) != UdpParseResult::kOk) {
      ++stats_.rejected;
      continue;
    }
    if (role_ == Role::kBind) {
      peer_ = from;
      has_peer_ = true;
    }
    if (!filter_.empty() && std::find(filter_.begin(), filter_.end(), frame.id) == filter_.end()) {
      ++stats_.filtered;
      continue;
    }
    ++stats_.received;
    out.frame = frame;
    out.stamp = stamp;
    return RxResult::kFrame;
  }
}

bool UdpTransport::wait(double timeout) { return wait_readable(fd_, timeout); }

}  // namespace rg::hw
