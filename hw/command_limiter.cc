#include "hw/command_limiter.h"

#include <algorithm>
#include <cmath>

namespace rg::hw {
namespace {

bool finite(const JointTarget& t) {
  return std::isfinite(t.q_des) && std::isfinite(t.qd_des) && std::isfinite(t.kp) &&
         std::isfinite(t.kd) && std::isfinite(t.tau_ff);
}

int clamp_field(double& x, Range r) {
  const double c = std::clamp(x, r.min, r.max);
  const int changed = c != x;
  x = c;
  return changed;
}

}  // namespace

CommandLimiter::CommandLimiter(const PlatformGeometry& g, const CanConfig& config) {
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config.motors[i];
    const double n = std::abs(m.direction * m.transmission);
    // the tighter of the joint's rating and what the drive's torque field can express
    const double tau = std::min(g.arm.tau_max[i], n * std::min(-m.ranges.t.min, m.ranges.t.max));
    limits_[i] = {{g.arm.q_min[i], g.arm.q_max[i]},
                  {-g.arm.qd_max[i], g.arm.qd_max[i]},
                  {-tau, tau},
                  {0.0, m.ranges.kp.max * n * n},
                  {0.0, m.ranges.kd.max * n * n}};
  }
  const GripperRanges& r = config.gripper.ranges;
  const double tau = std::min(g.finger.motor_tau_max, std::min(-r.t.min, r.t.max));
  for (int i = 0; i < kFingerJoints; ++i) {
    const int j = i % kFingerJointsPerFinger;
    limits_[kArmJoints + i] = {{g.finger.q_min[j], g.finger.q_max[j]},
                               {-g.finger.qd_max, g.finger.qd_max},
                               {-tau, tau},
                               {0.0, r.kp.max},
                               {0.0, r.kd.max}};
  }
}

LimitResult CommandLimiter::apply(JointCommand& command) const {
  LimitResult result;
  for (int i = 0; i < kCommandJoints; ++i) {
    JointTarget& t = i < kArmJoints ? command.arm[i] : command.finger[i - kArmJoints];
    if (!finite(t)) {
      result.non_finite = i;
      return result;
    }
    const JointLimits& l = limits_[i];
    const bool arm = i < kArmJoints;
    const int pv = clamp_field(t.q_des, l.q) + clamp_field(t.qd_des, l.qd);
    const int tau = clamp_field(t.tau_ff, l.tau);
    const int gain = clamp_field(t.kp, l.kp) + clamp_field(t.kd, l.kd);
    const int n = pv + tau + gain;
    result.by_kind[ClampKind::kPositionVelocity] += pv;
    result.by_kind[arm ? ClampKind::kArmTorque : ClampKind::kFingerTorque] += tau;
    result.by_kind[arm ? ClampKind::kArmGain : ClampKind::kFingerGain] += gain;
    result.clamped += n;
    result.clamped_by_joint[i] = n;
  }
  return result;
}

const char* command_joint_name(int joint) {
  static const char* names[kCommandJoints] = {
      "arm j1",           "arm j2",           "arm j3",          "arm j4",
      "arm j5",           "arm j6",           "arm j7",          "left finger abd",
      "left finger MCP",  "left finger PIP",  "left finger DIP", "right finger abd",
      "right finger MCP", "right finger PIP", "right finger DIP"};
  return joint >= 0 && joint < kCommandJoints ? names[joint] : "?";
}

}  // namespace rg::hw
