#include "control/input_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rg {
namespace {

constexpr double kAny = std::numeric_limits<double>::max();

// `in` when finite (clamped to [lo, hi]), else `last`.
void keep(double in, double lo, double hi, double& last) {
  if (std::isfinite(in)) last = std::clamp(in, lo, hi);
}

}  // namespace

void InputGuard::reset() {
  have_state_ = false;
  state_ = RobotState{};
  sensors_ = SensorFrame{};
  sensors_.proximity.fill(kMaxDistance);
}

const RobotState& InputGuard::state(const RobotState& m) {
  if (std::isfinite(m.time) && (!have_state_ || m.time > state_.time)) state_.time = m.time;
  have_state_ = true;
  const ArmGeometry& a = geometry_.arm;
  for (int i = 0; i < kArmJoints; ++i) {
    keep(m.arm_q[i], a.q_min[i] - kJointMargin, a.q_max[i] + kJointMargin, state_.arm_q[i]);
    const double qd = kRateFactor * a.qd_max[i], tau = kRateFactor * a.tau_max[i];
    keep(m.arm_qd[i], -qd, qd, state_.arm_qd[i]);
    keep(m.arm_tau[i], -tau, tau, state_.arm_tau[i]);
  }
  const FingerGeometry& f = geometry_.finger;
  const double qd = kRateFactor * f.qd_max, tau = kRateFactor * f.motor_tau_max;
  for (int i = 0; i < kFingerJoints; ++i) {
    const int j = i % kFingerJointsPerFinger;
    keep(m.finger_q[i], f.q_min[j] - kJointMargin, f.q_max[j] + kJointMargin, state_.finger_q[i]);
    keep(m.finger_qd[i], -qd, qd, state_.finger_qd[i]);
    keep(m.finger_tau[i], -tau, tau, state_.finger_tau[i]);
  }
  return state_;
}

const SensorFrame& InputGuard::sensors(const SensorFrame& m) {
  keep(m.timestamp, -kAny, kAny, sensors_.timestamp);
  for (int i = 0; i < kNumProximity; ++i) {
    // a negative distance is no reading at all, not an object touching the sensor
    if (m.proximity[i] >= 0) keep(m.proximity[i], 0.0, kMaxDistance, sensors_.proximity[i]);
    sensors_.proximity_valid[i] = m.proximity_valid[i];
  }
  for (int t = 0; t < 2; ++t) {
    const FingertipContact& in = m.tip[t];
    FingertipContact& out = sensors_.tip[t];
    for (int k = 0; k < 3; ++k) keep(in.force[k], -kMaxForce, kMaxForce, out.force[k]);
    // a location is an angle: any finite value is one
    keep(in.theta, -kAny, kAny, out.theta);
    keep(in.phi, -kAny, kAny, out.phi);
    out.in_contact = in.in_contact;
    sensors_.tip_valid[t] = m.tip_valid[t];
  }
  return sensors_;
}

}  // namespace rg
