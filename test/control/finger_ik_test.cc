#include "control/finger_ik.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

TEST(FingerIk, RoundTripsThroughForwardKinematics) {
  const FingerGeometry g;
  for (Finger f : {kLeft, kRight}) {
    for (double x : {0.09, 0.11, 0.13}) {
      for (double y_in : {0.03, 0.05, 0.08}) {
        for (double h : {-0.2, 0.0, 0.4}) {
          const double y = finger_side(f) * y_in;
          const FingerIkResult r = solve_finger_ik(g, f, x, y, h);
          if (!r.reachable) continue;
          const FingerFrames ff = finger_forward_kinematics(g, f, r.q);
          EXPECT_NEAR(ff.tip.x(), x, 1e-9);
          EXPECT_NEAR(ff.tip.y(), y, 1e-9);
          EXPECT_NEAR(finger_heading(r.q), h, 1e-12);
          EXPECT_GE(r.q[kPip], 0.0);  // the flexed branch
        }
      }
    }
  }
}

TEST(FingerIk, WithinLimitsKeepsEveryJointInRange) {
  const FingerGeometry g;
  const FingerIkResult r = solve_finger_ik_within_limits(g, kLeft, 0.12, 0.09, 0.0);
  for (int j = 0; j < kFingerJointsPerFinger; ++j) {
    EXPECT_GE(r.q[j], g.q_min[j]);
    EXPECT_LE(r.q[j], g.q_max[j]);
  }
  const FingerFrames ff = finger_forward_kinematics(g, kLeft, r.q);
  EXPECT_NEAR(ff.tip.x(), 0.12, 1e-9);
  EXPECT_NEAR(ff.tip.y(), 0.09, 1e-9);
}

TEST(FingerIk, OutOfReachIsFlagged) {
  EXPECT_FALSE(solve_finger_ik(FingerGeometry{}, kLeft, 0.30, 0.05, 0.0).reachable);
}

}  // namespace
}  // namespace rg
