#include "control/regrasp_planner.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

ObjectEstimate circle(double x, double r) {
  ObjectEstimate o;
  o.valid = true;
  o.centre = {x, 0, 0};
  o.radius = r;
  return o;
}

TEST(RegraspPlanner, ClassifiesTheThreeCases) {
  const ReflexParams p;  // r_power = 3 cm
  // (7) beyond both tips
  EXPECT_EQ(classify_regrasp(circle(0.15, 0.03), {0.12, 0.12}, p), RegraspKind::kPull);
  // (8) behind both tips, small
  EXPECT_EQ(classify_regrasp(circle(0.09, 0.025), {0.12, 0.12}, p), RegraspKind::kPinch);
  // (9) behind both tips, large
  EXPECT_EQ(classify_regrasp(circle(0.09, 0.035), {0.12, 0.12}, p), RegraspKind::kPower);
  // (9) tips on either side of x_obj
  EXPECT_EQ(classify_regrasp(circle(0.10, 0.02), {0.12, 0.08}, p), RegraspKind::kPower);
  EXPECT_EQ(classify_regrasp(ObjectEstimate{}, {0.12, 0.12}, p), RegraspKind::kNone);
}

TEST(RegraspPlanner, PullEndsCloserToThePalmAndPinchIsAntipodal) {
  const ReflexParams p;
  const RegraspGeometry g;
  const RegraspPlan pull =
      plan_regrasp(circle(0.15, 0.03), {Eigen::Vector3d(0.12, 0.02, 0), {0.12, -0.02, 0}}, p, g);
  ASSERT_EQ(pull.kind, RegraspKind::kPull);
  EXPECT_NEAR(pull.squeeze_centre.x(), g.pull_depth, 1e-12);
  const auto& last = pull.target[pull.waypoints - 1];
  EXPECT_LT(last[0].x, 0.15);
  EXPECT_EQ(pull.squeeze_waypoint, pull.waypoints - 1);

  const RegraspPlan pinch =
      plan_regrasp(circle(0.09, 0.025), {Eigen::Vector3d(0.12, 0.01, 0), {0.12, -0.01, 0}}, p, g);
  ASSERT_EQ(pinch.kind, RegraspKind::kPinch);
  const auto& t = pinch.target[pinch.waypoints - 1];
  EXPECT_NEAR(t[0].x, 0.09, 1e-12);  // across the widest line
  EXPECT_NEAR(t[0].y, -t[1].y, 1e-12);
  EXPECT_NEAR(t[0].y, 0.025 + g.tip_radius + g.clearance, 1e-12);
}

TEST(RegraspPlanner, EveryPlanOpensClearOfTheObjectFirst) {
  const ReflexParams p;
  const RegraspGeometry g;
  for (double x : {0.15, 0.09}) {
    const RegraspPlan plan =
        plan_regrasp(circle(x, 0.035), {Eigen::Vector3d(0.12, 0.02, 0), {0.12, -0.02, 0}}, p, g);
    ASSERT_GE(plan.waypoints, 2);
    EXPECT_GT(plan.target[0][0].y, 0.035 + g.tip_radius);
    EXPECT_LT(plan.target[0][1].y, -(0.035 + g.tip_radius));
  }
}

}  // namespace
}  // namespace rg
