#pragma once
// Smooth point-to-point trajectories of the palm position and yaw (gripper held horizontal).
//
// Each segment moves rest-to-rest along a straight line with minimum-jerk time scaling
//   s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5,  tau = t / T,
// so velocity and acceleration are zero at both ends and continuous everywhere; the yaw follows
// the same s(tau) the short way round. A CartesianTrajectory chains up to kMaxSegments of them
// (approach, lift, transport, ...), each starting where the previous one ends. A segment may
// start before the previous one has ended (a blend): the trajectory is then the sum of the
// segments' displacements, p(t) = p0 + sum_i (g_i - g_{i-1}) s((t - t_i) / T_i), which cuts the
// via point's corner instead of stopping at it and still ends at rest on the last goal. Fixed
// capacity, no heap. Positions in metres (world frame), yaw in radians about world z, time in
// seconds measured from the trajectory's start.

#include <Eigen/Core>
#include <array>

namespace rg {

struct CartesianWaypoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // palm origin [m], world
  double yaw = 0.0;                             // approach yaw [rad] about world z
};

struct CartesianSample {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // [m/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // [m/s^2]
  double yaw = 0.0;                             // [rad]
  double yaw_rate = 0.0;                        // [rad/s]
  double yaw_acceleration = 0.0;                // [rad/s^2]
};

// Limits that set a segment's duration when none is given.
struct CartesianLimits {
  double v_max = 0.5;         // peak palm speed [m/s]
  double a_max = 2.0;         // peak palm acceleration [m/s^2]
  double yaw_rate_max = 2.0;  // [rad/s]
  double yaw_acc_max = 8.0;   // [rad/s^2]
  double min_duration = 0.0;  // [s] lower bound on any segment
};

// peak |ds/dt| * T and peak |d2s/dt2| * T^2 of the minimum-jerk profile.
inline constexpr double kMinJerkPeakVelocity = 1.875;
inline constexpr double kMinJerkPeakAcceleration = 5.773502691896258;  // 10 / sqrt(3)

// the minimum-jerk blend s(u) = 10u^3 - 15u^4 + 6u^5 of the normalised time u (clamped to
// [0, 1]), and its rate ds/du.
inline double min_jerk(double u) {
  u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
  return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}
inline double min_jerk_rate(double u) {
  u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
  return 30.0 * u * u * (1.0 - u) * (1.0 - u);
}

// shortest duration [s] for a rest-to-rest minimum-jerk move of length distance whose peak speed
// and acceleration stay within v_max and a_max (non-positive limits are ignored).
double min_jerk_duration(double distance, double v_max, double a_max);

// one rest-to-rest minimum-jerk move.
struct MinJerkSegment {
  CartesianWaypoint start;
  CartesianWaypoint goal;
  double duration = 0.0;  // [s]; zero: the segment sits at goal (a step)

  // t in seconds since the segment's start, clamped to [0, duration].
  CartesianSample sample(double t) const;
};

// duration [s] for a move from start to goal within the limits.
double segment_duration(const CartesianWaypoint& start, const CartesianWaypoint& goal,
                        const CartesianLimits& limits);

class CartesianTrajectory {
 public:
  static constexpr int kMaxSegments = 8;

  CartesianTrajectory() = default;
  explicit CartesianTrajectory(const CartesianWaypoint& start) { reset(start); }

  // drop every segment and start (and hold) at start.
  void reset(const CartesianWaypoint& start);
  // append a move to goal taking duration [s]; duration <= 0 picks it from limits. blend in
  // [0, 1]: the move starts blend x the shorter of its and the previous move's durations before
  // the previous one ends (0: rest-to-rest at the via point). False (and nothing added) when
  // full or an input is not finite.
  bool add(const CartesianWaypoint& goal, double duration, const CartesianLimits& limits = {},
           double blend = 0.0);

  // the state at time t [s]; before 0 the start, after duration() the last goal, at rest.
  CartesianSample sample(double t) const;

  int size() const { return count_; }
  double duration() const { return total_duration_; }
  const CartesianWaypoint& start() const { return start_; }
  // the last goal (the start when empty).
  const CartesianWaypoint& goal() const;
  const MinJerkSegment& segment(int i) const { return segments_[i]; }
  // start time [s] of segment i.
  double segment_start_time(int i) const { return start_times_[i]; }
  // the blend segment i was added with (0 for the first).
  double segment_blend(int i) const { return blends_[i]; }

 private:
  CartesianWaypoint start_;
  std::array<MinJerkSegment, kMaxSegments> segments_{};
  std::array<double, kMaxSegments> start_times_{};
  std::array<double, kMaxSegments> blends_{};
  int count_ = 0;
  double total_duration_ = 0.0;
};

}  // namespace rg
