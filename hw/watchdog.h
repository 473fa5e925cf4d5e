#pragma once
// Reply watchdog: every device (the seven drives, the gripper board) must answer within
// `timeout`. Times are passed in, so it is exact to test.

#include <array>

#include "core/joint_layout.h"

namespace rg::hw {

inline constexpr int kDevices = kArmJoints + 1;  // motors j1..j7, then the gripper board

class Watchdog {
 public:
  explicit Watchdog(double timeout = 0.010) : timeout_(timeout) {}

  // Starts every device's clock at `now` (activation).
  void arm(double now) { last_.fill(now); }
  // A reply from `device` received at `t` [s].
  void feed(int device, double t) {
    if (t > last_[device]) last_[device] = t;
  }
  // The device silent longest, if longer than the timeout; -1 when all answered in time.
  int expired(double now) const {
    int worst = -1;
    for (int i = 0; i < kDevices; ++i) {
      if (now - last_[i] > timeout_ && (worst < 0 || last_[i] < last_[worst])) worst = i;
    }
    return worst;
  }
  double silence(int device, double now) const { return now - last_[device]; }
  double timeout() const { return timeout_; }

 private:
  double timeout_;
  std::array<double, kDevices> last_{};
};

}  // namespace rg::hw
