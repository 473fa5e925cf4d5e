#pragma once
// Joint angles drawn uniformly within each joint's limits, for the kinematics' property tests.

#include <random>

#include "control/arm_kinematics.h"
#include "control/finger_kinematics.h"
#include "control/platform_geometry.h"

namespace rg::testing {

inline ArmVector random_q(std::mt19937& rng, const ArmGeometry& arm) {
  ArmVector q;
  for (int i = 0; i < kArmJoints; ++i) {
    q[i] = std::uniform_real_distribution<double>(arm.q_min[i], arm.q_max[i])(rng);
  }
  return q;
}

inline FingerVector random_q(std::mt19937& rng, const FingerGeometry& g) {
  FingerVector q;
  for (int i = 0; i < kFingerJointsPerFinger; ++i) {
    q[i] = std::uniform_real_distribution<double>(g.q_min[i], g.q_max[i])(rng);
  }
  return q;
}

}  // namespace rg::testing
