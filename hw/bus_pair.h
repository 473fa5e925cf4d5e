#pragma once
// The robot's two CAN buses (hw/README.md "Buses and ids"): the arm drives on classic CAN, the
// gripper board on CAN FD, each behind a transport of its own. One transport may carry both (the
// emulator over one UDP port, a bench with one FD interface): then board is arm. A view that
// owns nothing.

#include <cstdint>
#include <string>

#include "core/joint_layout.h"
#include "hw/transport.h"

namespace rg::hw {

struct BusPair {
  Transport* arm = nullptr;
  Transport* board = nullptr;

  bool shared() const { return arm == board; }
  // Calls f(bus) for each distinct bus: the arm's, then the board's unless shared.
  template <class F>
  void for_each(F f) const {
    f(*arm);
    if (!shared()) f(*board);
  }
  // The bus of `device`: 0..6 the drives, kArmJoints the gripper board.
  Transport& of(int device) const { return device < kArmJoints ? *arm : *board; }
  // Blocks until either bus may have a frame or `timeout` [s] passes; true when readable.
  bool wait(double timeout) const;
  // "udp:127.0.0.1:5000" or "arm udp:127.0.0.1:5000, board udp:127.0.0.1:5001".
  std::string describe() const;
  std::uint64_t rejected() const;  // corrupt datagrams / malformed kernel frames, both buses
};

}  // namespace rg::hw
