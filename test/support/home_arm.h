#pragma once
// The arm's home pose for the simulation's tests: the palm horizontal at (0.42, 0, 0.85) m.

#include <gtest/gtest.h>

#include <array>

#include "control/arm_ik.h"
#include "control/platform_geometry.h"
#include "core/joint_layout.h"

namespace rg::testing {

inline std::array<double, kArmJoints> home_q() {
  const ArmIkResult ik = solve_arm_ik_horizontal(PlatformGeometry{}.arm, {0.42, 0.0, 0.85}, 0.0);
  EXPECT_TRUE(ik.success);
  std::array<double, kArmJoints> q{};
  for (int i = 0; i < kArmJoints; ++i) q[i] = ik.q[i];
  return q;
}

}  // namespace rg::testing
