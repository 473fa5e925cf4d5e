#include "control/finger_ik.h"

#include <gtest/gtest.h>

#include <cmath>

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

// An unreachable target is never handed on as an out-of-limit solution for a backend to clamp:
// the result stays inside every joint limit, is flagged, and is the nearest reachable tip.
TEST(FingerIk, UnreachableTargetGivesTheNearestPoseInsideTheLimits) {
  const FingerGeometry g;
  struct Target {
    double x, y_in, heading;
  };
  // beyond the finger's length; behind the finger bases; deep on the other finger's side
  for (const Target& t :
       {Target{0.30, 0.05, 0.0}, Target{-0.08, 0.0, 0.0}, Target{0.05, -0.09, 0.0}}) {
    for (Finger f : {kLeft, kRight}) {
      const double y = finger_side(f) * t.y_in;
      const FingerIkResult r = solve_finger_ik_within_limits(g, f, t.x, y, t.heading);
      EXPECT_FALSE(r.reachable) << t.x << " " << t.y_in;
      for (int j = 0; j < kFingerJointsPerFinger; ++j) {
        EXPECT_GE(r.q[j], g.q_min[j]) << j;
        EXPECT_LE(r.q[j], g.q_max[j]) << j;
      }
      const FingerFrames ff = finger_forward_kinematics(g, f, r.q);
      const double miss = std::hypot(ff.tip.x() - t.x, ff.tip.y() - y);
      EXPECT_NEAR(r.miss, miss, 1e-9);
      EXPECT_GT(miss, 1e-3);
      // no pose inside the limits comes closer (a coarse scan of MCP and PIP, DIP free)
      double best = 1e9;
      for (double q1 = g.q_min[kMcp]; q1 <= g.q_max[kMcp]; q1 += 0.02) {
        for (double q2 = g.q_min[kPip]; q2 <= g.q_max[kPip]; q2 += 0.02) {
          for (double q3 = g.q_min[kDip]; q3 <= g.q_max[kDip]; q3 += 0.1) {
            FingerVector q;
            q << 0.0, q1, q2, q3;
            const Eigen::Vector3d tip = finger_forward_kinematics(g, f, q).tip;
            best = std::min(best, std::hypot(tip.x() - t.x, tip.y() - y));
          }
        }
      }
      EXPECT_LE(miss, best + 2e-3) << "a pose inside the limits reaches " << best;
    }
  }
}

}  // namespace
}  // namespace rg
