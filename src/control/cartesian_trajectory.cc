#include "control/cartesian_trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rg {

namespace {

// wrap an angle difference into [-pi, pi).
double wrap_angle(double a) {
  return a - 2.0 * std::numbers::pi * std::floor((a + std::numbers::pi) / (2.0 * std::numbers::pi));
}

bool finite(const CartesianWaypoint& w) { return w.p.allFinite() && std::isfinite(w.yaw); }

}  // namespace

double min_jerk_duration(double distance, double v_max, double a_max) {
  distance = std::abs(distance);
  double t = 0.0;
  if (v_max > 0.0) t = std::max(t, kMinJerkPeakVelocity * distance / v_max);
  if (a_max > 0.0) t = std::max(t, std::sqrt(kMinJerkPeakAcceleration * distance / a_max));
  return t;
}

double segment_duration(const CartesianWaypoint& start, const CartesianWaypoint& goal,
                        const CartesianLimits& limits) {
  const double d = (goal.p - start.p).norm();
  const double dyaw = wrap_angle(goal.yaw - start.yaw);
  return std::max({min_jerk_duration(d, limits.v_max, limits.a_max),
                   min_jerk_duration(dyaw, limits.yaw_rate_max, limits.yaw_acc_max),
                   limits.min_duration});
}

CartesianSample MinJerkSegment::sample(double t) const {
  CartesianSample out;
  const Eigen::Vector3d dp = goal.p - start.p;
  const double dyaw = wrap_angle(goal.yaw - start.yaw);
  if (duration <= 0.0) {
    out.p = goal.p;
    out.yaw = start.yaw + dyaw;
    return out;
  }
  const double tau = std::clamp(t / duration, 0.0, 1.0);
  const double tau2 = tau * tau, tau3 = tau2 * tau;
  const double s = tau3 * (10.0 - 15.0 * tau + 6.0 * tau2);
  const double ds = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2) / duration;
  const double dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2) / (duration * duration);
  out.p = start.p + s * dp;
  out.v = ds * dp;
  out.a = dds * dp;
  out.yaw = start.yaw + s * dyaw;
  out.yaw_rate = ds * dyaw;
  out.yaw_acceleration = dds * dyaw;
  return out;
}

void CartesianTrajectory::reset(const CartesianWaypoint& start) {
  start_ = start;
  count_ = 0;
  total_duration_ = 0.0;
}

bool CartesianTrajectory::add(const CartesianWaypoint& goal, double duration,
                              const CartesianLimits& limits, double blend) {
  if (count_ >= kMaxSegments || !finite(goal) || !std::isfinite(duration) ||
      !std::isfinite(blend)) {
    return false;
  }
  MinJerkSegment& seg = segments_[count_];
  seg.start = count_ == 0 ? start_ : segments_[count_ - 1].goal;
  // keep the yaw continuous: the stored goal yaw is the unwrapped end of this segment.
  seg.goal = goal;
  seg.goal.yaw = seg.start.yaw + wrap_angle(goal.yaw - seg.start.yaw);
  seg.duration = duration > 0.0 ? duration : segment_duration(seg.start, seg.goal, limits);
  blend = count_ == 0 ? 0.0 : std::clamp(blend, 0.0, 1.0);
  const double overlap =
      count_ == 0 ? 0.0 : blend * std::min(seg.duration, segments_[count_ - 1].duration);
  blends_[count_] = blend;
  start_times_[count_] = total_duration_ - overlap;
  // a blended move never ends before the one it overlaps
  total_duration_ = std::max(total_duration_, start_times_[count_] + seg.duration);
  ++count_;
  return true;
}

const CartesianWaypoint& CartesianTrajectory::goal() const {
  return count_ == 0 ? start_ : segments_[count_ - 1].goal;
}

CartesianSample CartesianTrajectory::sample(double t) const {
  if (count_ == 0 || t <= 0.0) {
    CartesianSample out;
    out.p = start_.p;
    out.yaw = start_.yaw;
    return out;
  }
  // the last segment that has started (segments are few; a linear scan is cheapest).
  int i = 0;
  while (i + 1 < count_ && t >= start_times_[i + 1]) ++i;
  CartesianSample out = segments_[i].sample(t - start_times_[i]);
  // a blend: the earlier segments still running add what they have left to go
  for (int j = i - 1; j >= 0; --j) {
    const MinJerkSegment& seg = segments_[j];
    const double tj = t - start_times_[j];
    if (tj >= seg.duration) continue;
    const CartesianSample sj = seg.sample(tj);
    out.p += sj.p - seg.goal.p;
    out.v += sj.v;
    out.a += sj.a;
    out.yaw += sj.yaw - seg.goal.yaw;
    out.yaw_rate += sj.yaw_rate;
    out.yaw_acceleration += sj.yaw_acceleration;
  }
  return out;
}

}  // namespace rg
