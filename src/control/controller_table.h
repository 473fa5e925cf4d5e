#pragma once
// The controllers of Sec. V-A in one table: each one's name, the reflexes it runs (by name), its
// nominal open hand (Fig. 3), how the figures draw it and its Fig. 6 area. Every list of
// controllers, every name lookup and every per-controller constant reads this table, so a
// variant is one row: the paper's three below, or one more added with add_controller (an
// ablation such as "contour following alone"), which every study, scenario key and figure then
// knows by its name.

#include <array>
#include <string>
#include <vector>

#include "control/grasp_controller_config.h"

namespace rg {

// Fig. 3: (a) the baseline's fingertips the object's width plus a clearance apart
// (pose.baseline_*); (b) the reflex controllers' wider pose (pose.reflex_*)
enum class NominalPose { kObjectWidth, kWide };

struct ControllerSpec {
  ControllerKind kind;  // add_controller assigns it
  const char* name;
  ReflexSwitches reflexes;
  NominalPose pose;
  std::array<double, 3> set_colour;   // grid figure: the cells this set adds to the one before
  std::array<double, 3> line_colour;  // line figures
  double paper_area_mm2;              // Fig. 6 [mm^2]; 0: not in the paper
};

// The paper's three in its left-to-right order; a controller's rank is its index in the table.
inline constexpr std::array<ControllerSpec, 3> kPaperControllers{{
    // Sec. V-A: "a simple closing maneuver without any feedback"
    {ControllerKind::kBaseline,
     "baseline",
     {},
     NominalPose::kObjectWidth,
     {0.80, 0.80, 0.80},
     {0.45, 0.45, 0.45},
     11250.0},
    // "uses the collision avoidance and contour following reflexes but does not use the
    // re-grasping reflex"
    {ControllerKind::kPartial,
     "partial",
     {.collision_avoidance = true,
      .contour_following = true,
      .triggering = true,
      .evaluation = true,
      .regrasp = false},
     NominalPose::kWide,
     {0.62, 0.80, 0.95},
     {0.20, 0.50, 0.85},
     14530.0},
    // "uses all of the reflexes, including re-grasping"
    {ControllerKind::kFull,
     "full",
     {.collision_avoidance = true,
      .contour_following = true,
      .triggering = true,
      .evaluation = true,
      .regrasp = true},
     NominalPose::kWide,
     {0.30, 0.69, 0.29},
     {0.20, 0.62, 0.20},
     17500.0},
}};

// Every controller: the paper's three, then the added ones in the order they were added.
const std::vector<ControllerSpec>& controller_table();
// Adds `spec` as the table's next row and returns the kind it was given. Its name must be new and
// [a-z0-9_]+ (it names files, columns and keys); throws ConfigError otherwise. Call it at start-up,
// before a scenario is loaded or a study runs: lookups do not lock.
ControllerKind add_controller(ControllerSpec spec);

const ControllerSpec& controller_spec(ControllerKind kind);
// The row named `name`, or null.
const ControllerSpec* find_controller(const std::string& name);
// Every name, in the table's order.
std::vector<std::string> controller_names();
// The row's index; the table's size for a name not in it (sorted after the paper's).
int controller_rank(const std::string& name);

}  // namespace rg
