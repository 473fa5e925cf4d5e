#include "control/arm_reach.h"

#include <algorithm>
#include <cmath>

namespace rg {
namespace {

constexpr double kMaxSlowdown = 4.0;  // a path is never slowed more than this in all

}  // namespace

TrajectoryReach check_trajectory_reach(const ArmGeometry& arm, const CartesianTrajectory& path,
                                       double dt, SwivelSelector selector) {
  TrajectoryReach reach;
  reach.min_margin = 1e9;
  const int jumps0 = selector.jumps();
  const int n = static_cast<int>(std::ceil(path.duration() / dt));
  ArmVector last_q = ArmVector::Zero();
  bool have_last = false;
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(k * dt, path.duration());
    const CartesianSample s = path.sample(t);
    const int jumps_before = selector.jumps();
    const ArmIkResult r = selector.solve(arm, s.p, s.yaw, k == 0 ? 0.0 : dt);
    if (!r.success) {
      if (reach.reachable) {
        reach.reachable = false;
        reach.first_unreachable_time = t;
        reach.first_unreachable = s.p;
        reach.status = r.status;
      }
      ++reach.unreachable_samples;
      continue;
    }
    reach.min_margin = std::min(reach.min_margin, joint_limit_margin(arm, r.q));
    if (have_last && selector.jumps() == jumps_before && t > (k - 1) * dt) {
      const double step = t - (k - 1) * dt;
      for (int i = 0; i < kArmJoints; ++i) {
        reach.peak_speed_ratio =
            std::max(reach.peak_speed_ratio, std::abs(r.q[i] - last_q[i]) / step / arm.qd_max[i]);
      }
    }
    last_q = r.q;
    have_last = true;
  }
  reach.swivel_jumps = selector.jumps() - jumps0;
  reach.end_swivel = selector.swivel();
  return reach;
}

CartesianTrajectory scaled_in_time(const CartesianTrajectory& path, double factor) {
  CartesianTrajectory out(path.start());
  for (int i = 0; i < path.size(); ++i) {
    const MinJerkSegment& s = path.segment(i);
    // a zero-duration step stays a step
    out.add(s.goal, s.duration > 0 ? s.duration * factor : 0.0, CartesianLimits{0, 0, 0, 0, 0},
            path.segment_blend(i));
  }
  return out;
}

CartesianTrajectory fit_joint_speeds(const ArmGeometry& arm, const CartesianTrajectory& path,
                                     double dt, const SwivelSelector& selector,
                                     double speed_fraction, TrajectoryReach& reach) {
  reach = check_trajectory_reach(arm, path, dt, selector);
  // the ratio falls as 1/factor where the joints move smoothly; where it does not fall, a
  // joint steps between IK branches (the wrist's q5/q7 turn), which no slowing removes: the
  // path is then kept as it was (the step is in the check's peak, and tracked as a lag)
  CartesianTrajectory out = path;
  double factor = 1.0;
  for (int round = 0; round < 3 && reach.reachable && reach.peak_speed_ratio > speed_fraction;
       ++round) {
    const double more =
        std::min(1.05 * reach.peak_speed_ratio / speed_fraction, kMaxSlowdown / factor);
    if (more <= 1.0 + 1e-9) break;
    const CartesianTrajectory slower = scaled_in_time(out, more);
    const TrajectoryReach r = check_trajectory_reach(arm, slower, dt, selector);
    if (!r.reachable || r.peak_speed_ratio > 0.9 * reach.peak_speed_ratio) break;
    out = slower;
    reach = r;
    factor *= more;
  }
  return out;
}

Eigen::Vector3d front_of_shoulder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double z) {
  return {std::max({a.x(), b.x(), kFrontOfShoulderX}), 0.5 * (a.y() + b.y()), z};
}

}  // namespace rg
