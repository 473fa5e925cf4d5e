#pragma once
// Inverse kinematics of one finger in the grasp plane (abduction held at zero): the joint angles
// that put the fingertip centre at a point of the gripper's x-y plane with a given heading.
//
// The heading h is the distal link's direction measured from the gripper's +x axis, positive
// towards the other finger (the same for both fingers): h = 0 points the fingertip straight
// ahead, h > 0 turns it inward. MCP and PIP form a two-link chain to the DIP joint; the branch
// with PIP >= 0 (flexed inward, as the real finger bends) is taken; DIP sets the heading.

#include "control/finger_kinematics.h"

namespace rg {

struct FingerIkResult {
  FingerVector q = FingerVector::Zero();
  // false: out of reach; q is then the closest solve_finger_ik gets along the same direction, or
  // the nearest pose inside the limits (solve_finger_ik_within_limits)
  bool reachable = false;
  double miss = 0.0;  // [m] tip distance from the target when it was not reachable
};

FingerIkResult solve_finger_ik(const FingerGeometry& g, Finger finger, double tip_x, double tip_y,
                               double heading);
// As solve_finger_ik, with the heading closest to `preferred` (scanned in 0.01 rad steps up to
// 1 rad either way) whose solution keeps every joint inside the finger's limits. When none does,
// the target is out of reach: the result is the nearest tip position inside the limits, with
// reachable = false and `miss` its distance from the target, so that the caller counts it and
// no backend ever has to clamp a command.
FingerIkResult solve_finger_ik_within_limits(const FingerGeometry& g, Finger finger, double tip_x,
                                             double tip_y, double preferred);
// The heading h of a finger's distal link for joint angles q (inverse of the above's h).
double finger_heading(const FingerVector& q);

}  // namespace rg
