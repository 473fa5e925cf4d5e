#include "control/joint_move.h"

#include <algorithm>
#include <cmath>

#include "control/cartesian_trajectory.h"

namespace rg {
JointMove::JointMove(const ArmGeometry& arm, const ArmVector& q0, const ArmVector& q1,
                     double speed_fraction, double min_duration)
    : q0_(q0), dq_(q1 - q0), duration_(min_duration) {
  for (int i = 0; i < kArmJoints; ++i) {
    duration_ = std::max(
        duration_, kMinJerkPeakVelocity * std::abs(dq_[i]) / (speed_fraction * arm.qd_max[i]));
  }
}

void JointMove::sample(double t, ArmVector& q, ArmVector& qd) const {
  const double s = duration_ > 0 ? std::clamp(t / duration_, 0.0, 1.0) : 1.0;
  q = q0_ + min_jerk(s) * dq_;
  qd = (duration_ > 0 ? min_jerk_rate(s) / duration_ : 0.0) * dq_;
}

}  // namespace rg
