// The arm's redundancy and the whole-path reach check (arm_swivel.h, arm_reach.h).
#include "control/arm_reach.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace rg
