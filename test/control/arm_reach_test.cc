// The arm's redundancy and the whole-path reach check (arm_swivel.h, arm_reach.h).
#include "control/arm_reach.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control/joint_move.h"

namespace rg {
namespace {

constexpr double kDt = 1.0 / 300.0;

TEST(ArmSwivel, ReachesShelfPreGraspsTheZeroSwivelRuleCannot) {
  const ArmGeometry arm;
  // a horizontal palm 0.2 m in front of the shoulder axis at shelf height: q5 leaves its limit
  // with q3 = 0, a turned elbow reaches it
  const Eigen::Vector3d palm(0.20, -0.10, 0.75);
  EXPECT_FALSE(solve_arm_ik_horizontal(arm, palm, 0.0).success);
  SwivelSelector selector;
  const ArmIkResult r = selector.solve(arm, palm, 0.0, 0.0);
  ASSERT_TRUE(r.success);
  EXPECT_NE(selector.swivel(), 0.0);
  EXPECT_GE(joint_limit_margin(arm, r.q), 0.0);
  // the joint angles put the palm where it was asked
  EXPECT_LT((palm_pose(arm, r.q).p - palm).norm(), 1e-9);
  EXPECT_NEAR(arm_swivel(arm, r.q), selector.swivel(), 1e-6);
}

TEST(ArmSwivel, StaysAtZeroWhereTheAnalyticRuleHasMargin) {
  const ArmGeometry arm;
  SwivelSelector selector;
  const Eigen::Vector3d palm(0.45, 0.0, 0.75);
  const ArmIkResult r = selector.solve(arm, palm, 0.0, 0.0);
  ASSERT_TRUE(r.success);
  EXPECT_EQ(selector.swivel(), 0.0);
  EXPECT_EQ(r.q, solve_arm_ik_horizontal(arm, palm, 0.0).q);
}

TEST(ArmReach, FindsAnUnreachableMiddleBetweenReachableEnds) {
  const ArmGeometry arm;
  // both ends reachable; the straight line between passes the shoulder's vertical axis at its
  // height, where no swivel reaches a horizontal palm
  const Eigen::Vector3d a(0.20, -0.30, 0.90), b(0.20, 0.30, 0.90);
  SwivelSelector probe;
  ASSERT_TRUE(probe.solve(arm, a, 0.0, 0.0).success);
  probe.reset();
  ASSERT_TRUE(probe.solve(arm, b, 0.0, 0.0).success);
  probe.reset();
  ASSERT_FALSE(probe.solve(arm, Eigen::Vector3d(0.20, 0.0, 0.90), 0.0, 0.0).success);

  CartesianTrajectory path({a, 0.0});
  path.add({b, 0.0}, 2.0);
  const TrajectoryReach r = check_trajectory_reach(arm, path, kDt, SwivelSelector{});
  EXPECT_FALSE(r.reachable);
  EXPECT_GT(r.first_unreachable_time, 0.0);
  EXPECT_LT(r.first_unreachable_time, path.duration());
  EXPECT_LT(std::abs(r.first_unreachable.y()), 0.3);
  EXPECT_GT(r.unreachable_samples, 0);
}

TEST(ArmReach, ASmoothReachablePathMovesTheSwivelWithinItsRate) {
  const ArmGeometry arm;
  // from in front of the shelf (zero swivel) in to a pre-grasp that needs a turned elbow
  CartesianTrajectory path({Eigen::Vector3d(0.40, -0.10, 0.80), 0.0});
  path.add({Eigen::Vector3d(0.20, -0.10, 0.75), 0.0}, 2.0);
  SwivelSelector selector;
  const TrajectoryReach r = check_trajectory_reach(arm, path, kDt, selector);
  EXPECT_TRUE(r.reachable);
  EXPECT_EQ(r.swivel_jumps, 0);
  EXPECT_GE(r.min_margin, 0.0);
  // sample by sample, as the tracker runs it: the swivel never steps more than its rate allows
  double last = 0.0;
  for (int k = 0; k * kDt <= path.duration(); ++k) {
    const CartesianSample s = path.sample(k * kDt);
    ASSERT_TRUE(selector.solve(arm, s.p, s.yaw, k == 0 ? 0.0 : kDt).success) << k;
    EXPECT_LE(std::abs(selector.swivel() - last), selector.policy().rate_max * kDt + 1e-12) << k;
    last = selector.swivel();
  }
}

TEST(ArmReach, SlowingAPathLowersItsJointSpeedsInProportion) {
  const ArmGeometry arm;
  CartesianTrajectory path({Eigen::Vector3d(0.45, -0.20, 0.80), 0.0});
  path.add({Eigen::Vector3d(0.45, 0.20, 0.80), 0.0}, 0.5);
  const TrajectoryReach fast = check_trajectory_reach(arm, path, kDt, SwivelSelector{});
  const TrajectoryReach slow =
      check_trajectory_reach(arm, scaled_in_time(path, 2.0), kDt, SwivelSelector{});
  ASSERT_TRUE(fast.reachable && slow.reachable);
  EXPECT_NEAR(slow.peak_speed_ratio, 0.5 * fast.peak_speed_ratio, 0.02 * fast.peak_speed_ratio);
  TrajectoryReach fitted;
  const CartesianTrajectory f =
      fit_joint_speeds(arm, path, kDt, SwivelSelector{}, 0.5 * fast.peak_speed_ratio, fitted);
  EXPECT_LE(fitted.peak_speed_ratio, 0.5 * fast.peak_speed_ratio);
  EXPECT_GT(f.duration(), path.duration());
}

TEST(ArmSwivel, NeverSwingsTheElbowBelowTheHorizontal) {
  // near the shoulder's axis only large swivels reach a horizontal palm; beyond max_abs the
  // elbow would swing into the shelf and the pedestal, so those poses are out of reach
  const ArmGeometry arm;
  SwivelPolicy wide;
  wide.max_abs = 3.1;
  SwivelPolicy bounded;
  int bounded_only_unreachable = 0;
  for (double x = 0.10; x <= 0.30; x += 0.01) {
    for (double y = -0.15; y <= 0.15; y += 0.01) {
      SwivelSelector a(wide), b(bounded);
      const ArmIkResult ra = a.solve(arm, {x, y, 0.76}, 0.0, 0.0);
      const ArmIkResult rb = b.solve(arm, {x, y, 0.76}, 0.0, 0.0);
      if (rb.success) {
        EXPECT_LE(std::abs(b.swivel()), bounded.max_abs + 1e-9);
      }
      if (ra.success && !rb.success) ++bounded_only_unreachable;
      EXPECT_FALSE(rb.success && !ra.success) << "the bound only removes solutions";
    }
  }
  EXPECT_GT(bounded_only_unreachable, 0) << "the grid reaches the elbow-low region";
}

TEST(JointMove, StartsAndEndsAtRestWithinTheSpeedLimit) {
  const ArmGeometry arm;
  ArmVector q0 = ArmVector::Zero(), q1 = ArmVector::Zero();
  q0 << -1.2, -0.8, 0.0, 2.0, -1.2, 1.2, 0.0;
  q1 << 0.3, 0.4, 0.2, 1.5, -0.6, 0.6, 0.5;
  const double fraction = 0.3;
  const JointMove move(arm, q0, q1, fraction);
  ArmVector q, qd;
  move.sample(0.0, q, qd);
  EXPECT_EQ(q, q0);
  EXPECT_LT(qd.norm(), 1e-12);
  move.sample(move.duration(), q, qd);
  EXPECT_LT((q - q1).norm(), 1e-12);
  EXPECT_LT(qd.norm(), 1e-12);
  double peak = 0.0;
  for (double t = 0; t <= move.duration(); t += 1e-3) {
    move.sample(t, q, qd);
    for (int i = 0; i < kArmJoints; ++i) {
      peak = std::max(peak, std::abs(qd[i]) / arm.qd_max[i]);
      // between the ends: inside the box the ends span
      EXPECT_GE(q[i], std::min(q0[i], q1[i]) - 1e-12);
      EXPECT_LE(q[i], std::max(q0[i], q1[i]) + 1e-12);
    }
  }
  EXPECT_LE(peak, fraction + 1e-6);
  EXPECT_GT(peak, 0.95 * fraction) << "no slower than the limit asks";
}

}  // namespace
}  // namespace rg
