#pragma once
// What the planner (< 1 Hz) hands the reflex controller: where the object is and where it goes.

#include <array>
#include <limits>

namespace rg {

enum class GraspApproach {
  kSide,       // the paper's: horizontally along approach_yaw, then close
  kFromAbove,  // down onto the object with the hand open around it, then close (wide, low
               // objects such as a bowl, which a side approach pushes up and away)
};

struct Goal {
  // estimated object centre [m], world frame (the grid study commands the nominal location).
  std::array<double, 3> target{};
  // where to set the object down [m], world frame: the object centre at release.
  std::array<double, 3> place{};
  // gripper approach heading [rad] about world z; the gripper is held horizontal.
  double approach_yaw = 0.0;
  GraspApproach approach = GraspApproach::kSide;
  // kFromAbove: palm -> object centre along the heading [m], and the fingertips' surface gap
  // while the hand comes down [m]; the tips then close at that depth.
  double palm_depth = 0.0;
  double open_gap = 0.0;
  // [m] world z above which the hand may cross the space in front of the target on its way to
  // the approach (the planner's highest object top and a margin); +inf: nowhere, the hand stays
  // behind the approach's start (the grid study, whose planner sees no scene)
  double transit_clear_z = std::numeric_limits<double>::infinity();
  // [m] world z the palm carries the grasped object at, from the lift to above the place, so
  // that the object's bottom clears the other objects; -inf: the task's lift height only
  double carry_clear_z = -std::numeric_limits<double>::infinity();
  // [m] world x, y the held object's centre passes through between the lift and the place (the
  // clutter planner: in front of the shelf's opening, so that it swings to the bin only once out
  // of it); NaN: half way along its straight line from the lift to above the place
  std::array<double, 2> carry_via{std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::quiet_NaN()};
  // incremented by the planner for every new target; the controller restarts on a change.
  int id = 0;
};

}  // namespace rg
