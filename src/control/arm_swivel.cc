#include "control/arm_swivel.h"

#include <algorithm>
#include <cmath>

namespace rg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// the joint angles at swivel s, or a negative margin when the analytic solver found none.
double margin_at(const ArmGeometry& arm, const Eigen::Vector3d& palm, double yaw, double s,
                 ArmIkResult& r) {
  r = solve_arm_ik_horizontal(arm, palm, yaw, s);
  if (r.status != ArmIkStatus::kOk && r.status != ArmIkStatus::kJointLimit) return -1e9;
  return joint_limit_margin(arm, r.q);
}

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace

double arm_swivel(const ArmGeometry& arm, const ArmVector& q) {
  const ArmFrames f = arm_forward_kinematics(arm, q);
  const ArmIkResult zero = solve_arm_ik(arm, f.palm.p, f.palm.R, 0.0);
  if (zero.status != ArmIkStatus::kOk && zero.status != ArmIkStatus::kJointLimit) return 0.0;
  const Eigen::Vector3d u = (f.wrist_centre - f.shoulder).normalized();
  auto off_axis = [&](const Eigen::Vector3d& e) {
    const Eigen::Vector3d v = e - f.shoulder;
    return Eigen::Vector3d(v - v.dot(u) * u);
  };
  const Eigen::Vector3d a = off_axis(arm_forward_kinematics(arm, zero.q).elbow);
  const Eigen::Vector3d b = off_axis(f.elbow);
  const double s = std::atan2(a.cross(b).dot(u), a.dot(b));
  return std::abs(s) < 1e-9 ? 0.0 : s;
}

double joint_limit_margin(const ArmGeometry& arm, const ArmVector& q) {
  double m = 1e9;
  for (int i = 0; i < kArmJoints; ++i) {
    m = std::min({m, q[i] - arm.q_min[i], arm.q_max[i] - q[i]});
  }
  return m;
}

ArmIkResult SwivelSelector::solve(const ArmGeometry& arm, const Eigen::Vector3d& palm, double yaw,
                                  double dt) {
  ArmIkResult r;
  const double margin = policy_.margin;
  // the choice: zero when it keeps the margin, else the nearest swivel to the last that does
  double choice = 0.0;
  bool found = margin_at(arm, palm, yaw, 0.0, r) >= margin;
  // out of reach or not finite: no swivel changes the shoulder-wrist distance
  if (r.status != ArmIkStatus::kOk && r.status != ArmIkStatus::kJointLimit) return r;
  // the swivel nearest the last one (within max_abs) whose margin is at least `needed`
  auto nearest = [&](double needed) {
    const int n = static_cast<int>(std::ceil(kPi / policy_.search_step));
    for (int k = 0; k <= n; ++k) {
      for (int sign : {1, -1}) {
        const double s = wrap(swivel_ + sign * k * policy_.search_step);
        if (std::abs(s) <= policy_.max_abs && margin_at(arm, palm, yaw, s, r) >= needed) {
          choice = s;
          return true;
        }
        if (k == 0) break;
      }
    }
    return false;
  };
  // else, when no swivel keeps the margin, the nearest that is inside the limits at all
  if (!found) found = nearest(margin) || nearest(0.0);
  if (!found) {
    r.success = false;
    if (r.status == ArmIkStatus::kOk) r.status = ArmIkStatus::kJointLimit;
    return r;
  }
  // approach the choice at the rate limit when that stays inside the limits
  // the first call (dt = 0) starts from the arm's own swivel when that reaches the pose
  const double step = policy_.rate_max * std::max(dt, 0.0);
  const double delta = wrap(choice - swivel_);
  if (std::abs(delta) > step) {
    ArmIkResult limited;
    const double s = wrap(swivel_ + std::copysign(step, delta));
    if (margin_at(arm, palm, yaw, s, limited) >= 0.0) {
      swivel_ = s;
      limited.success = true;
      limited.status = ArmIkStatus::kOk;
      limited.limit_joint = -1;
      return limited;
    }
    ++jumps_;
    margin_at(arm, palm, yaw, choice, r);
  }
  swivel_ = choice;
  r.success = true;
  r.status = ArmIkStatus::kOk;
  r.limit_joint = -1;
  return r;
}

}  // namespace rg
