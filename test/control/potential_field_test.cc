#include "control/potential_field.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

const FieldDirections kDirs{{0, 1, 0}, {1, 0, 0}, {0, -1, 0}};  // a left fingertip, straight

TEST(PotentialField, InactiveBeyondEveryThreshold) {
  const FingertipField f = potential_field({0.2, 0.2, 0.2}, kDirs, ReflexParams{}, true, true);
  EXPECT_FALSE(f.any());
  EXPECT_EQ(f.force.norm(), 0.0);
}

TEST(PotentialField, OutAndForwardOnlyRepel) {
  const ReflexParams p;
  // 3 cm from an obstacle outside: pushed inward by K_out * 6 cm (eq. 3 with d_des = d_thresh)
  FingertipField f = potential_field({0.03, 0.2, 0.2}, kDirs, p, true, true);
  EXPECT_TRUE(f.active[0]);
  EXPECT_NEAR(f.force.y(), -p.k_out * 0.06, 1e-12);
  // forward: pushed back
  f = potential_field({0.2, 0.05, 0.2}, kDirs, p, true, true);
  EXPECT_NEAR(f.force.x(), -p.k_fwd * 0.04, 1e-12);
  // just inside the threshold the force is ~0 (continuous at activation)
  f = potential_field({0.0899, 0.2, 0.2}, kDirs, p, true, true);
  EXPECT_NEAR(f.force.norm(), 0.0, p.k_out * 1e-4 + 1e-12);
}

TEST(PotentialField, InwardAttractsBetweenDesAndThreshAndRepelsCloser) {
  const ReflexParams p;
  const FingertipField attract = potential_field({0.2, 0.2, 0.08}, kDirs, p, true, true);
  EXPECT_LT(attract.force.y(), 0.0);  // towards the object (e_in = -y)
  EXPECT_NEAR(attract.force.y(), -p.k_in * 0.02, 1e-12);
  const FingertipField repel = potential_field({0.2, 0.2, 0.03}, kDirs, p, true, true);
  EXPECT_GT(repel.force.y(), 0.0);
  const FingertipField hold = potential_field({0.2, 0.2, p.d_in_des}, kDirs, p, true, true);
  EXPECT_TRUE(hold.active[2]);
  EXPECT_NEAR(hold.force.norm(), 0.0, 1e-12);
}

TEST(PotentialField, SwitchesTurnFieldsOff) {
  const ReflexParams p;
  EXPECT_FALSE(potential_field({0.01, 0.01, 0.2}, kDirs, p, false, true).any());
  EXPECT_FALSE(potential_field({0.2, 0.2, 0.01}, kDirs, p, true, false).any());
}

TEST(PotentialField, FieldsSumAsEquationThree) {
  const ReflexParams p;
  const FingertipField f = potential_field({0.05, 0.06, 0.04}, kDirs, p, true, true);
  const Eigen::Vector3d expected = p.k_out * (0.05 - 0.09) * kDirs.out +
                                   p.k_fwd * (0.06 - 0.09) * kDirs.forward +
                                   p.k_in * (0.04 - 0.06) * kDirs.in;
  EXPECT_TRUE(f.force.isApprox(expected, 1e-12));
}

}  // namespace
}  // namespace rg
