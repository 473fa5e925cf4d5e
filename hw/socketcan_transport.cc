#include "hw/socketcan_transport.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "hw/socket_io.h"

namespace rg::hw {

std::string socketcan_fix(const std::string& iface) {
  return "bring the bus up with `ip link set " + iface +
         " up type can bitrate 1000000 dbitrate 5000000 fd on`, or use --transport udp:HOST:PORT";
}

SocketCanTransport::SocketCanTransport(const std::string& iface, bool need_fd) : Transport(iface) {
  if (iface.empty() || iface.size() >= IFNAMSIZ) {
    throw ConfigError("--iface '" + iface + "': not a network interface name");
  }
  fd_ = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    const std::string why = std::strerror(errno);
    throw ConfigError(iface + ": this kernel has no SocketCAN (socket(AF_CAN): " + why +
                      "); load it (`modprobe can_raw`) and " + socketcan_fix(iface));
  }
  auto fail = [&](const std::string& what) {
    const std::string why = errno_text(iface + ": " + what);
    close(fd_);
    fd_ = -1;
    throw ConfigError(why + "; " + socketcan_fix(iface));
  };
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, iface.c_str(), IFNAMSIZ - 1);
  if (ioctl(fd_, SIOCGIFINDEX, &ifr) != 0) fail("no such CAN interface");
  const int index = ifr.ifr_ifindex;
  if (ioctl(fd_, SIOCGIFFLAGS, &ifr) == 0 && !(ifr.ifr_flags & IFF_UP)) {
    errno = ENETDOWN;
    fail("interface is down");
  }
  if (need_fd) {
    if (ioctl(fd_, SIOCGIFMTU, &ifr) != 0 || ifr.ifr_mtu != CANFD_MTU) {
      errno = EPROTONOSUPPORT;
      fail("not in CAN FD mode (the gripper board needs FD)");
    }
  }
  const int on = 1;
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof(on)) != 0) {
    fail("CAN_RAW_FD_FRAMES");
  }
  // bus-off, controller problems and tx timeouts arrive as error frames
  const can_err_mask_t errors =
      CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_TX_TIMEOUT | CAN_ERR_RESTARTED;
  setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof(errors));
  enable_rx_timestamps(fd_);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = index;
  if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) fail("bind");
}

SocketCanTransport::~SocketCanTransport() {
  if (fd_ >= 0) close(fd_);
}

void SocketCanTransport::set_filter(const std::vector<std::uint32_t>& ids) {
  std::vector<can_filter> filters;
  for (std::uint32_t id : ids) {
    const bool ext = id > CAN_SFF_MASK;
    filters.push_back({ext ? (id | CAN_EFF_FLAG) : id,
                       ext ? (CAN_EFF_FLAG | CAN_EFF_MASK) : (CAN_EFF_FLAG | CAN_SFF_MASK)});
  }
  const void* data = filters.empty() ? nullptr : filters.data();
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, data,
                 static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0) {
    throw ConfigError(errno_text(name_ + ": CAN_RAW_FILTER"));
  }
}

Status SocketCanTransport::send(const CanFrame& frame) {
  if (!valid_can_id(frame.id, frame.flags) || !valid_can_length(frame.len, frame.fd())) {
    error_ = name_ + ": refusing to send a malformed frame (id or length)";
    ++stats_.send_errors;
    return Status::kError;
  }
  canfd_frame f{};
  f.can_id = frame.id | ((frame.flags & CanFrame::kExtended) ? CAN_EFF_FLAG : 0);
  f.len = frame.len;
  if (frame.flags & CanFrame::kBrs) f.flags |= CANFD_BRS;
  std::memcpy(f.data, frame.data.data(), frame.len);
  const std::size_t size = frame.fd() ? CANFD_MTU : CAN_MTU;
  const ssize_t n = write(fd_, &f, size);
  if (n != static_cast<ssize_t>(size)) {
    // ENOBUFS: the tx queue is full, which on a healthy bus at our rates means nobody acks
    error_ = n < 0 ? errno_text(name_ + ": send") : name_ + ": short write";
    ++stats_.send_errors;
    return Status::kError;
  }
  ++stats_.sent;
  return Status::kOk;
}

RxResult SocketCanTransport::receive(RxFrame& out) {
  for (;;) {
    canfd_frame f{};
    double stamp = 0.0;
    const ssize_t n = receive_stamped(fd_, &f, sizeof(f), stamp);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return RxResult::kEmpty;
      error_ = errno_text(name_ + ": receive");
      return RxResult::kError;
    }
    if (n != CAN_MTU && n != CANFD_MTU) {
      ++stats_.rejected;
      continue;
    }
    if (f.can_id & CAN_ERR_FLAG) {
      if (f.can_id & CAN_ERR_BUSOFF) {
        error_ = name_ + ": bus-off (the controller left the bus after too many errors)";
        return RxResult::kError;
      }
      if (f.can_id & CAN_ERR_TX_TIMEOUT) {
        error_ = name_ + ": transmit timeout";
        return RxResult::kError;
      }
      ++stats_.bus_errors;
      continue;
    }
    if (f.can_id & CAN_RTR_FLAG) {
      ++stats_.rejected;
      continue;
    }
    CanFrame& frame = out.frame;
    frame = CanFrame{};
    const bool ext = f.can_id & CAN_EFF_FLAG;
    frame.id = f.can_id & (ext ? CAN_EFF_MASK : CAN_SFF_MASK);
    frame.flags = static_cast<std::uint8_t>((ext ? CanFrame::kExtended : 0) |
                                            (n == CANFD_MTU ? CanFrame::kFd : 0) |
                                            ((f.flags & CANFD_BRS) ? CanFrame::kBrs : 0));
    frame.len = f.len > 64 ? 64 : f.len;
    std::memcpy(frame.data.data(), f.data, frame.len);
    out.stamp = stamp;
    ++stats_.received;
    return RxResult::kFrame;
  }
}

bool SocketCanTransport::wait(double timeout) { return wait_readable(fd_, timeout); }

}  // namespace rg::hw
