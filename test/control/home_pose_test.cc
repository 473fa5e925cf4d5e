#include "control/home_pose.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control/finger_ik.h"

namespace rg {
namespace {

constexpr ControllerKind kKinds[] = {ControllerKind::kBaseline, ControllerKind::kPartial,
                                     ControllerKind::kFull};

// the surface gap between the left tip at `tip` and the right one mirrored
double surface_gap(const FingerGeometry& finger, const TipTarget& tip) {
  return 2.0 * (tip.y - finger.tip_radius);
}

TEST(NominalTip, TheBaselinesGapIsTheObjectsWidthPlusTheClearance) {
  const FingerGeometry finger;
  NominalPoses poses;
  poses.baseline_object_width = 0.07;
  poses.baseline_clearance = 0.012;
  EXPECT_DOUBLE_EQ(nominal_gap(poses, ControllerKind::kBaseline), 0.082);
  const TipTarget tip = nominal_tip(finger, poses, ControllerKind::kBaseline);
  EXPECT_NEAR(surface_gap(finger, tip), 0.082, 1e-12);
  EXPECT_DOUBLE_EQ(tip.x, poses.tip_x);
}

TEST(NominalTip, TheReflexControllersOpenToTheWidePose) {
  const FingerGeometry finger;
  const NominalPoses poses;
  const double baseline = nominal_tip(finger, poses, ControllerKind::kBaseline).y;
  for (ControllerKind kind : {ControllerKind::kPartial, ControllerKind::kFull}) {
    EXPECT_DOUBLE_EQ(nominal_gap(poses, kind), poses.reflex_gap) << to_string(kind);
    const TipTarget tip = nominal_tip(finger, poses, kind);
    EXPECT_NEAR(surface_gap(finger, tip), poses.reflex_gap, 1e-12) << to_string(kind);
    EXPECT_GT(tip.y, baseline) << to_string(kind);  // wider than the baseline's
  }
}

// The baseline's heading is the base-to-tip direction: the finger nearly straight, its tip on
// the line from the base at that heading.
TEST(NominalTip, TheBaselineHeadsAlongTheBaseToTipLine) {
  const FingerGeometry finger;
  for (ControllerKind kind : {ControllerKind::kBaseline}) {
    const TipTarget tip = nominal_tip(finger, NominalPoses{}, kind);
    const double along = std::hypot(tip.x - finger.base_x, tip.y - finger.base_half_spacing);
    EXPECT_NEAR(finger.base_x + along * std::cos(tip.heading), tip.x, 1e-12) << to_string(kind);
    EXPECT_NEAR(finger.base_half_spacing - along * std::sin(tip.heading), tip.y, 1e-12)
        << to_string(kind);
  }
}

// The wide pose puts the fingertips where the group's public potential-field demo opens them
// (saloutos/brl_gripper, finger_demos/potential_fields.py: MCR, MCP, PIP, DIP = 0, 0.4, -1.1,
// 1.2 rad in hand.xml's convention, 0, -0.4, 1.1, -1.2 closing-positive), within hand.xml's
// joint ranges, with the distal link on the base-to-tip line.
TEST(NominalTip, TheWidePosesTipsAreThePublicDemos) {
  const FingerGeometry finger;
  FingerVector demo;
  demo << 0.0, -0.4, 1.1, -1.2;
  const TipTarget tip = nominal_tip(finger, NominalPoses{}, ControllerKind::kFull);
  const std::array<double, kFingerJoints> q = open_hand_q(finger, tip);
  for (Finger f : {kLeft, kRight}) {
    const FingerFrames want = finger_forward_kinematics(finger, f, demo);
    FingerVector got;
    for (int j = 0; j < kFingerJointsPerFinger; ++j) got[j] = q[f * kFingerJointsPerFinger + j];
    const FingerFrames have = finger_forward_kinematics(finger, f, got);
    // the pose keys hold the demo's tip to 0.1 mm
    EXPECT_NEAR(have.tip.x(), want.tip.x(), 1e-4) << "finger " << f;
    EXPECT_NEAR(have.tip.y(), want.tip.y(), 1e-4) << "finger " << f;
    EXPECT_NEAR(finger_heading(got),
                std::atan2(finger.base_half_spacing - tip.y, tip.x - finger.base_x), 2e-3);
  }
}

// Every kind's tip centre is reached inside the joint limits (open_hand_q's solver: the heading
// is the preferred one, the nearest inside the limits is taken; the straight line's would ask
// DIP for more extension than it has).
TEST(NominalTip, LiesWithinTheFingersReach) {
  const FingerGeometry finger;
  for (ControllerKind kind : kKinds) {
    const TipTarget tip = nominal_tip(finger, NominalPoses{}, kind);
    for (Finger f : {kLeft, kRight}) {
      const FingerIkResult r =
          solve_finger_ik_within_limits(finger, f, tip.x, finger_side(f) * tip.y, tip.heading);
      EXPECT_TRUE(r.reachable) << to_string(kind);
      for (int j = 0; j < kFingerJointsPerFinger; ++j) {
        EXPECT_GE(r.q[j], finger.q_min[j]) << to_string(kind) << " joint " << j;
        EXPECT_LE(r.q[j], finger.q_max[j]) << to_string(kind) << " joint " << j;
      }
      const FingerFrames ff = finger_forward_kinematics(finger, f, r.q);
      EXPECT_NEAR(ff.tip.x(), tip.x, 1e-9) << to_string(kind);
      EXPECT_NEAR(ff.tip.y(), finger_side(f) * tip.y, 1e-9) << to_string(kind);
    }
  }
}

// The open hand is the left pose mirrored: the same joint angles (closing-positive for both
// fingers), the right tip at -y.
TEST(NominalTip, TheOpenHandIsMirrorSymmetric) {
  const FingerGeometry finger;
  for (ControllerKind kind : kKinds) {
    const TipTarget tip = nominal_tip(finger, NominalPoses{}, kind);
    const std::array<double, kFingerJoints> q = open_hand_q(finger, tip);
    const FingerVector left = finger_joints(q, kLeft), right = finger_joints(q, kRight);
    for (int j = 0; j < kFingerJointsPerFinger; ++j) {
      EXPECT_NEAR(left[j], right[j], 1e-12) << to_string(kind) << " joint " << j;
    }
    const Eigen::Vector3d l = finger_forward_kinematics(finger, kLeft, left).tip;
    const Eigen::Vector3d r = finger_forward_kinematics(finger, kRight, right).tip;
    EXPECT_NEAR(l.x(), r.x(), 1e-12) << to_string(kind);
    EXPECT_NEAR(l.y(), -r.y(), 1e-12) << to_string(kind);
    EXPECT_NEAR(l.y(), tip.y, 1e-9) << to_string(kind);
  }
}

}  // namespace
}  // namespace rg
