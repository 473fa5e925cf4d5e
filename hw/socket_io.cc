#include "hw/socket_io.h"

#include <poll.h>
#include <sys/socket.h>
#include <time.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace rg::hw {
namespace {

double to_seconds(const timespec& t) { return static_cast<double>(t.tv_sec) + t.tv_nsec * 1e-9; }

std::atomic<ClockSource*> g_clock{nullptr};

}  // namespace

void set_clock_source(ClockSource* clock) { g_clock = clock; }

double monotonic_now() {
  if (ClockSource* c = g_clock.load()) return c->now();
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return to_seconds(t);
}

void sleep_until(double t) {
  if (ClockSource* c = g_clock.load()) return c->sleep_until(t);
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(std::floor(t));
  ts.tv_nsec = static_cast<long>((t - std::floor(t)) * 1e9);
  if (ts.tv_nsec >= 1000000000L) ts.tv_nsec = 999999999L;
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

bool wait_readable(int fd, double timeout) { return wait_readable(fd, -1, timeout); }

bool wait_readable(int fd_a, int fd_b, double timeout) {
  if (ClockSource* c = g_clock.load()) return c->wait_readable(fd_a, fd_b, timeout);
  // poll() skips a negative descriptor
  pollfd p[2] = {{fd_a, POLLIN, 0}, {fd_b, POLLIN, 0}};
  if (timeout < 0) timeout = 0;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(timeout);
  ts.tv_nsec = static_cast<long>((timeout - static_cast<double>(ts.tv_sec)) * 1e9);
  return ppoll(p, 2, &ts, nullptr) > 0;
}

bool enable_rx_timestamps(int fd) {
  const int on = 1;
  return setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on)) == 0;
}

ssize_t receive_stamped(int fd, void* buf, std::size_t size, double& stamp, void* from,
                        std::size_t from_size) {
  iovec iov{buf, size};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_name = from;
  msg.msg_namelen = static_cast<socklen_t>(from_size);
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof(control);
  const ssize_t n = recvmsg(fd, &msg, MSG_DONTWAIT);
  if (n < 0) return n;
  stamp = monotonic_now();
  if (g_clock.load() != nullptr) return n;  // a simulated clock: received now, in its time
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec rx{};
      std::memcpy(&rx, CMSG_DATA(c), sizeof(rx));
      // the kernel stamps with CLOCK_REALTIME: shift by the current offset between the clocks
      timespec real{};
      clock_gettime(CLOCK_REALTIME, &real);
      const double mapped = stamp - (to_seconds(real) - to_seconds(rx));
      // a stamp from the future or far past means the realtime clock jumped: keep "now"
      if (mapped <= stamp && stamp - mapped < 1.0) stamp = mapped;
    }
  }
  return n;
}

std::string errno_text(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace rg::hw
