#include "wire/wire_clamps.h"

#include "wire/can_config.h"
#include "wire/quantize.h"

namespace rg::hw {

std::uint64_t ClampCounts::total() const {
  std::uint64_t sum = 0;
  for (std::uint64_t v : n) sum += v;
  return sum;
}

ClampCounts& ClampCounts::operator+=(const ClampCounts& other) {
  for (int k = 0; k < kClampKinds; ++k) n[k] += other.n[k];
  return *this;
}

const char* clamp_kind_name(ClampKind kind) {
  static const char* names[kClampKinds] = {"arm_tau", "arm_gain", "finger_tau", "finger_gain",
                                           "pos_vel"};
  const int k = static_cast<int>(kind);
  return k >= 0 && k < kClampKinds ? names[k] : "?";
}

ClampCounts count_wire_clamps(const JointCommand& command, const CanConfig& config) {
  ClampCounts c;
  auto count = [&](ClampKind kind, double x, Range r) { c[kind] += saturates(x, r); };
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config.motors[i];
    // in the drive's units, as encode_motor_command sees the field
    const MotorCommand mc = joint_to_motor(command.arm[i], m);
    count(ClampKind::kPositionVelocity, mc.p, m.ranges.p);
    count(ClampKind::kPositionVelocity, mc.v, m.ranges.v);
    count(ClampKind::kArmGain, mc.kp, m.ranges.kp);
    count(ClampKind::kArmGain, mc.kd, m.ranges.kd);
    count(ClampKind::kArmTorque, mc.t, m.ranges.t);
  }
  // the board's fields travel times its scale over the scaled range (gripper_codec.cc)
  const GripperRanges& r = config.gripper.ranges;
  const double s = r.scale;
  auto scaled = [s](Range x) { return Range{x.min * s, x.max * s}; };
  for (const JointTarget& t : command.finger) {
    count(ClampKind::kPositionVelocity, t.q_des, r.p);
    count(ClampKind::kPositionVelocity, t.qd_des, r.v);
    count(ClampKind::kFingerGain, t.kp * s, scaled(r.kp));
    count(ClampKind::kFingerGain, t.kd * s, scaled(r.kd));
    count(ClampKind::kFingerTorque, t.tau_ff * s, scaled(r.t));
  }
  return c;
}

std::string clamp_counts_text(const ClampCounts& counts) {
  std::string out;
  for (int k = 0; k < kClampKinds; ++k) {
    if (counts.n[k] == 0) continue;
    if (!out.empty()) out += ", ";
    out += clamp_kind_name(static_cast<ClampKind>(k));
    out += ' ';
    out += std::to_string(counts.n[k]);
  }
  return out;
}

}  // namespace rg::hw
