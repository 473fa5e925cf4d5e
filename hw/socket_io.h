#pragma once
// What both socket transports share: the monotonic clock, waiting on a descriptor, and receiving
// with the kernel's receive timestamp (SO_TIMESTAMPNS, CLOCK_REALTIME, mapped to CLOCK_MONOTONIC).

#include <sys/types.h>

#include <cstddef>
#include <string>

namespace rg::hw {

// A clock other than the system's, for tests (test/support/sim_clock.h): while one is set,
// monotonic_now, sleep_until, wait_readable and the receive stamps read it, so that the emulator
// and the backend can run in lockstep on one simulated time whatever the machine's load.
class ClockSource {
 public:
  virtual ~ClockSource() = default;
  virtual double now() = 0;
  virtual void sleep_until(double t) = 0;
  virtual bool wait_readable(int fd_a, int fd_b, double timeout) = 0;
};
// nullptr: CLOCK_MONOTONIC again. Set while no other thread uses the clock.
void set_clock_source(ClockSource* clock);

// [s] CLOCK_MONOTONIC (or the clock source's).
double monotonic_now();

// Sleeps until monotonic time `t` [s] (absolute, so a late wake-up does not shift the schedule).
void sleep_until(double t);

// poll() for readability; true when readable (or on an error the next receive will report).
bool wait_readable(int fd, double timeout);
// The same for two descriptors: true when either is readable.
bool wait_readable(int fd_a, int fd_b, double timeout);

// Turns on kernel receive timestamps; false when the socket does not support them.
bool enable_rx_timestamps(int fd);

// recvmsg() into `buf`; `stamp` [s, monotonic] is the kernel's receive time, or now without one;
// the sender's address goes to `from` (`from_size` bytes) when given. Returns recvmsg's result
// (-1 with errno set, EAGAIN when nothing is pending).
ssize_t receive_stamped(int fd, void* buf, std::size_t size, double& stamp, void* from = nullptr,
                        std::size_t from_size = 0);

// "what: strerror(errno)".
std::string errno_text(const std::string& what);

}  // namespace rg::hw
