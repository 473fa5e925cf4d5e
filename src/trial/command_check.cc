#include "trial/command_check.h"

#include <cmath>
#include <cstdio>

namespace rg {

CommandLimits command_limits(const mjModel* m, const PlatformMap& map) {
  CommandLimits out;
  auto joint_range = [&](int i, int joint) {
    const bool limited = m->jnt_limited[joint];
    out.q_lo[i] = limited ? m->jnt_range[2 * joint] : -INFINITY;
    out.q_hi[i] = limited ? m->jnt_range[2 * joint + 1] : INFINITY;
  };
  auto ctrl_max = [&](int a) {
    return m->actuator_ctrllimited[a] ? std::fmax(std::fabs(m->actuator_ctrlrange[2 * a]),
                                                  std::fabs(m->actuator_ctrlrange[2 * a + 1])) *
                                            std::fabs(m->actuator_gear[6 * a])
                                      : INFINITY;
  };
  for (int i = 0; i < kArmJoints; ++i) {
    const int a = map.arm_actuator[i];
    joint_range(i, m->actuator_trnid[2 * a]);
    out.tau_max[i] = ctrl_max(a);
  }
  for (int f = 0; f < 2; ++f) {
    for (int j = 0; j < kFingerJointsPerFinger; ++j) {
      const int i = f * kFingerJointsPerFinger + j;
      joint_range(kArmJoints + i, map.finger_joint[i]);
      // joint torque = R^T tau_motor: joint j sees column j of R times each motor's torque
      double tau = 0.0;
      for (int k = 0; k < kFingerJointsPerFinger; ++k) {
        const int a = map.finger_actuator[f * kFingerJointsPerFinger + k];
        tau += std::fabs(map.coupling[f](k, j)) * ctrl_max(a);
      }
      out.tau_max[kArmJoints + i] = tau;
    }
  }
  return out;
}

bool CommandCheck::check(const JointCommand& cmd, double time) {
  constexpr double kTol = 1e-9;
  char why[160] = "";
  for (int i = 0; i < kArmJoints + kFingerJoints && !why[0]; ++i) {
    const JointTarget& t = i < kArmJoints ? cmd.arm[i] : cmd.finger[i - kArmJoints];
    const char* part = i < kArmJoints ? "arm" : "finger";
    const int n = i < kArmJoints ? i + 1 : i - kArmJoints;
    if (!std::isfinite(t.q_des) || !std::isfinite(t.qd_des) || !std::isfinite(t.kp) ||
        !std::isfinite(t.kd) || !std::isfinite(t.tau_ff)) {
      std::snprintf(why, sizeof(why), "%s %d: non-finite field", part, n);
    } else if (t.kp < 0 || t.kd < 0) {
      std::snprintf(why, sizeof(why), "%s %d: negative gain", part, n);
    } else if (t.q_des < limits_.q_lo[i] - kTol || t.q_des > limits_.q_hi[i] + kTol) {
      std::snprintf(why, sizeof(why), "%s %d: q_des %.4f outside [%.4f, %.4f] rad", part, n,
                    t.q_des, limits_.q_lo[i], limits_.q_hi[i]);
    } else if (std::fabs(t.tau_ff) > limits_.tau_max[i] + kTol) {
      std::snprintf(why, sizeof(why), "%s %d: |tau_ff| %.3f > %.3f N m", part, n, t.tau_ff,
                    limits_.tau_max[i]);
    }
  }
  if (!why[0]) return true;
  if (violations_++ == 0) {
    char buf[200];
    std::snprintf(buf, sizeof(buf), "t=%.3f s: %s", time, why);
    first_ = buf;
  }
  return false;
}

}  // namespace rg
