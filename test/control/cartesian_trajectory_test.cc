#include "control/cartesian_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "control/arm_reach.h"

namespace rg {
namespace {

CartesianWaypoint waypoint(double x, double y, double z, double yaw) {
  CartesianWaypoint w;
  w.p = Eigen::Vector3d(x, y, z);
  w.yaw = yaw;
  return w;
}

TEST(MinJerk, DurationMeetsTheLimits) {
  // 0.3 m at 0.5 m/s and 2 m/s^2: speed-limited (1.125 s) vs accel-limited (0.93 s).
  EXPECT_NEAR(min_jerk_duration(0.3, 0.5, 2.0), 1.875 * 0.3 / 0.5, 1e-12);
  EXPECT_NEAR(min_jerk_duration(0.3, 5.0, 2.0), std::sqrt(10.0 / std::sqrt(3.0) * 0.3 / 2.0),
              1e-12);
  EXPECT_EQ(min_jerk_duration(0.0, 0.5, 2.0), 0.0);

  // sampled peaks of a limit-timed segment stay within the limits and touch one of them.
  MinJerkSegment seg;
  seg.start = waypoint(0, 0, 0, 0);
  seg.goal = waypoint(0.3, 0.1, -0.05, 0);
  CartesianLimits limits;
  seg.duration = segment_duration(seg.start, seg.goal, limits);
  double v_peak = 0, a_peak = 0;
  for (int i = 0; i <= 10000; ++i) {
    const CartesianSample s = seg.sample(seg.duration * i / 10000.0);
    v_peak = std::max(v_peak, s.v.norm());
    a_peak = std::max(a_peak, s.a.norm());
  }
  EXPECT_LE(v_peak, limits.v_max * (1 + 1e-9));
  EXPECT_LE(a_peak, limits.a_max * (1 + 1e-9));
  EXPECT_GT(std::max(v_peak / limits.v_max, a_peak / limits.a_max), 0.999);
}

TEST(CartesianTrajectory, EndpointsAreReachedAtRest) {
  CartesianTrajectory traj(waypoint(0.3, 0.0, 0.9, 0.0));
  ASSERT_TRUE(traj.add(waypoint(0.5, 0.1, 0.8, 0.4), 1.5));
  ASSERT_TRUE(traj.add(waypoint(0.5, 0.1, 0.95, 0.4), 0.0));  // duration from the limits
  ASSERT_TRUE(traj.add(waypoint(0.4, -0.2, 0.95, -0.3), 2.0));
  EXPECT_EQ(traj.size(), 3);
  EXPECT_NEAR(traj.segment_start_time(1), 1.5, 1e-12);
  EXPECT_NEAR(traj.duration(), 3.5 + traj.segment(1).duration, 1e-12);

  for (int i = 0; i <= traj.size(); ++i) {
    const double t = i < traj.size() ? traj.segment_start_time(i) : traj.duration();
    const CartesianWaypoint& w = i == 0 ? traj.start() : traj.segment(i - 1).goal;
    const CartesianSample s = traj.sample(t);
    EXPECT_LT((s.p - w.p).norm(), 1e-12) << "waypoint " << i;
    EXPECT_NEAR(s.yaw, w.yaw, 1e-12);
    EXPECT_LT(s.v.norm(), 1e-12);
    EXPECT_LT(s.a.norm(), 1e-9);
    EXPECT_NEAR(s.yaw_rate, 0.0, 1e-12);
  }
  // before the start and after the end: holding.
  EXPECT_LT((traj.sample(-1.0).p - traj.start().p).norm(), 1e-15);
  const CartesianSample end = traj.sample(traj.duration() + 5.0);
  EXPECT_LT((end.p - Eigen::Vector3d(0.4, -0.2, 0.95)).norm(), 1e-12);
  EXPECT_NEAR(end.yaw, -0.3, 1e-12);
  EXPECT_EQ(end.v.norm(), 0.0);
}

TEST(CartesianTrajectory, VelocityIsTheDerivativeAndEverythingIsContinuous) {
  CartesianTrajectory traj(waypoint(0.3, 0.0, 0.9, 0.0));
  ASSERT_TRUE(traj.add(waypoint(0.55, 0.05, 0.78, 0.3), 1.2));
  ASSERT_TRUE(traj.add(waypoint(0.55, 0.05, 0.95, 0.3), 0.6));
  ASSERT_TRUE(traj.add(waypoint(0.35, -0.25, 0.95, -0.5), 1.7));
  constexpr double kH = 1e-5;
  double max_jump = 0.0;
  CartesianSample previous = traj.sample(0.0);
  for (double t = kH; t < traj.duration() - kH; t += 0.0137) {
    const CartesianSample s = traj.sample(t);
    const CartesianSample sp = traj.sample(t + kH), sm = traj.sample(t - kH);
    // central differences: truncation ~ jerk * h^2 / 6, far below 1e-6.
    EXPECT_LT(((sp.p - sm.p) / (2 * kH) - s.v).norm(), 1e-6) << "t " << t;
    EXPECT_LT(((sp.v - sm.v) / (2 * kH) - s.a).norm(), 1e-5) << "t " << t;
    EXPECT_NEAR((sp.yaw - sm.yaw) / (2 * kH), s.yaw_rate, 1e-6) << "t " << t;
    max_jump = std::max(max_jump, (s.p - previous.p).norm());
    previous = s;
  }
  // 13.7 ms steps at <= ~0.5 m/s peak move well under a centimetre: no jumps at segment joins.
  EXPECT_LT(max_jump, 0.01);
  // continuity across each join.
  for (int i = 1; i < traj.size(); ++i) {
    const double t = traj.segment_start_time(i);
    const CartesianSample a = traj.sample(t - 1e-9), b = traj.sample(t + 1e-9);
    EXPECT_LT((a.p - b.p).norm(), 1e-8);
    EXPECT_LT((a.v - b.v).norm(), 1e-6);
    EXPECT_NEAR(a.yaw, b.yaw, 1e-8);
  }
}

TEST(CartesianTrajectory, YawGoesTheShortWayRound) {
  CartesianTrajectory traj(waypoint(0, 0, 0, 3.0));
  ASSERT_TRUE(traj.add(waypoint(0, 0, 0, -3.0), 1.0));
  // 3.0 -> -3.0 is 0.283 rad through pi, not 6 rad back through zero.
  EXPECT_NEAR(traj.sample(1.0).yaw, 2.0 * std::numbers::pi - 3.0, 1e-12);
  EXPECT_GT(traj.sample(0.5).yaw, 3.0);
}

TEST(CartesianTrajectory, CapacityAndBadInputAreRefused) {
  CartesianTrajectory traj(waypoint(0, 0, 0, 0));
  for (int i = 0; i < CartesianTrajectory::kMaxSegments; ++i) {
    EXPECT_TRUE(traj.add(waypoint(0.01 * (i + 1), 0, 0, 0), 0.1));
  }
  EXPECT_FALSE(traj.add(waypoint(1, 0, 0, 0), 0.1));
  EXPECT_EQ(traj.size(), CartesianTrajectory::kMaxSegments);
  traj.reset(waypoint(0, 0, 0, 0));
  EXPECT_EQ(traj.size(), 0);
  EXPECT_FALSE(traj.add(waypoint(std::nan(""), 0, 0, 0), 0.1));
  EXPECT_FALSE(traj.add(waypoint(0, 0, 0, 0), std::nan("")));
  EXPECT_EQ(traj.size(), 0);
}

TEST(CartesianTrajectory, ABlendCutsTheViaPointsCornerAndEndsAtRestOnTheGoal) {
  // a lift of 0.1 m, then 0.4 m across: rest-to-rest it stops at the via point
  const CartesianWaypoint start = waypoint(0, 0, 0, 0), lifted = waypoint(0, 0, 0.1, 0);
  const CartesianWaypoint across = waypoint(0.4, 0, 0.1, 1.0);
  CartesianTrajectory stop(start), blend(start);
  ASSERT_TRUE(stop.add(lifted, 0.6));
  ASSERT_TRUE(stop.add(across, 1.2));
  ASSERT_TRUE(blend.add(lifted, 0.6));
  ASSERT_TRUE(blend.add(across, 1.2, {}, 0.5));
  // the second move starts half of the shorter move (0.3 s) early
  EXPECT_NEAR(blend.segment_start_time(1), 0.3, 1e-12);
  EXPECT_NEAR(blend.duration(), stop.duration() - 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(blend.segment_blend(1), 0.5);
  // at the old via point's time the blended palm is moving, sideways and up at once
  const CartesianSample mid = blend.sample(0.45);
  EXPECT_GT(mid.v.x(), 0.01);
  EXPECT_GT(mid.v.z(), 0.01);
  EXPECT_LT(mid.p.z(), 0.1);
  EXPECT_GT(mid.p.x(), 0.0);
  // the sum of the two moves is their sum at every instant, and the velocity its derivative
  for (double t = 0.0; t <= blend.duration(); t += 0.01) {
    const CartesianSample s = blend.sample(t);
    const double u1 = min_jerk(t / 0.6), u2 = min_jerk((t - 0.3) / 1.2);
    EXPECT_NEAR(s.p.z(), 0.1 * u1, 1e-12);
    EXPECT_NEAR(s.p.x(), 0.4 * u2, 1e-12);
    EXPECT_NEAR(s.yaw, 1.0 * u2, 1e-12);
    const double h = 1e-6;
    const Eigen::Vector3d dp = (blend.sample(t + h).p - blend.sample(t - h).p) / (2 * h);
    if (t > h && t < blend.duration() - h) {
      EXPECT_LT((dp - s.v).norm(), 1e-6);
    }
  }
  // it ends on the goal, at rest
  const CartesianSample end = blend.sample(blend.duration());
  EXPECT_LT((end.p - across.p).norm(), 1e-12);
  EXPECT_LT(end.v.norm(), 1e-12);
  EXPECT_NEAR(end.yaw, 1.0, 1e-12);
  // blend 0 is the rest-to-rest chain
  CartesianTrajectory zero(start);
  ASSERT_TRUE(zero.add(lifted, 0.6));
  ASSERT_TRUE(zero.add(across, 1.2, {}, 0.0));
  for (double t = 0.0; t <= stop.duration(); t += 0.05) {
    EXPECT_LT((zero.sample(t).p - stop.sample(t).p).norm(), 1e-15);
  }
}

TEST(CartesianTrajectory, ABlendIsKeptWhenThePathIsSlowed) {
  CartesianTrajectory path(waypoint(0, 0, 0, 0));
  ASSERT_TRUE(path.add(waypoint(0, 0, 0.1, 0), 0.5));
  ASSERT_TRUE(path.add(waypoint(0.3, 0, 0.1, 0), 1.0, {}, 0.4));
  const CartesianTrajectory slow = scaled_in_time(path, 2.0);
  EXPECT_NEAR(slow.duration(), 2.0 * path.duration(), 1e-12);
  EXPECT_NEAR(slow.segment_start_time(1), 2.0 * path.segment_start_time(1), 1e-12);
  EXPECT_LT((slow.sample(1.0).p - path.sample(0.5).p).norm(), 1e-12);
}

}  // namespace
}  // namespace rg
