#pragma once
// What the planner (< 1 Hz) hands the reflex controller: where the object is and where it goes.

#include <array>

namespace rg {

struct Goal {
  // estimated object centre [m], world frame (the grid study commands the nominal location).
  std::array<double, 3> target{};
  // where to set the object down [m], world frame: the object centre at release.
  std::array<double, 3> place{};
  // gripper approach heading [rad] about world z; the gripper is held horizontal.
  double approach_yaw = 0.0;
  // incremented by the planner for every new target; the controller restarts on a change.
  int id = 0;
};

}  // namespace rg
