#include "hw/bus_pair.h"

#include "hw/socket_io.h"

namespace rg::hw {

bool BusPair::wait(double timeout) const {
  if (shared()) return arm->wait(timeout);
  const int a = arm->poll_fd(), b = board->poll_fd();
  if (a >= 0 && b >= 0) return wait_readable(a, b, timeout);
  // a transport without a descriptor: split the timeout between the two
  return arm->wait(0.5 * timeout) || board->wait(0.5 * timeout);
}

std::string BusPair::describe() const {
  if (shared()) return arm->name();
  return "arm " + arm->name() + ", board " + board->name();
}

std::uint64_t BusPair::rejected() const {
  return arm->stats().rejected + (shared() ? 0 : board->stats().rejected);
}

}  // namespace rg::hw
