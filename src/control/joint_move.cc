#include "control/joint_move.h"

#include <algorithm>
#include <cmath>

namespace rg {
namespace {

constexpr double kMinJerkPeak = 1.875;  // peak of d/ds of the minimum-jerk blend

}  // namespace

JointMove::JointMove(const ArmGeometry& arm, const ArmVector& q0, const ArmVector& q1,
                     double speed_fraction, double min_duration)
    : q0_(q0), dq_(q1 - q0), duration_(min_duration) {
  for (int i = 0; i < kArmJoints; ++i) {
    duration_ =
        std::max(duration_, kMinJerkPeak * std::abs(dq_[i]) / (speed_fraction * arm.qd_max[i]));
  }
}

void JointMove::sample(double t, ArmVector& q, ArmVector& qd) const {
  const double s = duration_ > 0 ? std::clamp(t / duration_, 0.0, 1.0) : 1.0;
  const double blend = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  const double rate = duration_ > 0 ? 30.0 * s * s * (1.0 - s) * (1.0 - s) / duration_ : 0.0;
  q = q0_ + blend * dq_;
  qd = rate * dq_;
}

}  // namespace rg
