#include "control/command_bounds.h"

#include <algorithm>
#include <cmath>

namespace rg {
namespace {

bool finite(const JointTarget& t) {
  return std::isfinite(t.q_des) && std::isfinite(t.qd_des) && std::isfinite(t.kp) &&
         std::isfinite(t.kd) && std::isfinite(t.tau_ff);
}

}  // namespace

CommandBounds::CommandBounds(const PlatformGeometry& g) {
  for (int i = 0; i < kArmJoints; ++i) {
    limits_[i] = {g.arm.q_min[i], g.arm.q_max[i], g.arm.qd_max[i], g.arm.tau_max[i]};
  }
  for (int i = 0; i < kFingerJoints; ++i) {
    const int j = i % kFingerJointsPerFinger;
    limits_[kArmJoints + i] = {g.finger.q_min[j], g.finger.q_max[j], g.finger.qd_max,
                               g.finger.motor_tau_max};
  }
}

void CommandBounds::apply(JointCommand& command, const RobotState& fallback) {
  for (int i = 0; i < kArmJoints + kFingerJoints; ++i) {
    const bool arm = i < kArmJoints;
    JointTarget& t = arm ? command.arm[i] : command.finger[i - kArmJoints];
    const Limits& l = limits_[i];
    if (!finite(t)) {
      ++corrections_;
      if (have_good_[i]) {
        t = last_good_[i];
        t.tau_ff = 0.0;  // a held feed-forward could push against what went wrong
      } else {
        const double q = arm ? fallback.arm_q[i] : fallback.finger_q[i - kArmJoints];
        t = {std::isfinite(q) ? q : 0.0, 0.0, 0.0, 0.0, 0.0};
      }
    }
    const JointTarget before = t;
    t.q_des = std::clamp(t.q_des, l.q_min, l.q_max);
    t.qd_des = std::clamp(t.qd_des, -l.qd_max, l.qd_max);
    t.tau_ff = std::clamp(t.tau_ff, -l.tau_max, l.tau_max);
    t.kp = std::max(t.kp, 0.0);
    t.kd = std::max(t.kd, 0.0);
    corrections_ += (t.q_des != before.q_des) + (t.qd_des != before.qd_des) +
                    (t.tau_ff != before.tau_ff) + (t.kp != before.kp) + (t.kd != before.kd);
    last_good_[i] = t;
    have_good_[i] = true;
  }
}

}  // namespace rg
