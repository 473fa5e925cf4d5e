// The controller table (control/controller_table.h) is the one place a controller is defined:
// every kind has exactly one row, names are unique, and what the rest of the code asks of a
// controller (its name, its switches, its pose, its rank) comes back from that row.

#include "control/controller_table.h"

#include <gtest/gtest.h>

#include <set>

#include "core/error.h"

namespace rg {
namespace {

TEST(ControllerTable, EveryKindHasOneRowAndNamesAreUnique) {
  std::set<std::string> names;
  for (const ControllerSpec& c : controller_table()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    EXPECT_EQ(&controller_spec(c.kind), &c) << c.name;
    EXPECT_EQ(controller_kind(c.name), c.kind);
    EXPECT_STREQ(to_string(c.kind), c.name);
  }
  EXPECT_EQ(names.size(), controller_table().size());
  EXPECT_EQ(controller_names(), (std::vector<std::string>{"baseline", "partial", "full"}));
  EXPECT_THROW(controller_kind("fuller"), ConfigError);
  EXPECT_EQ(find_controller("fuller"), nullptr);
}

TEST(ControllerTable, ThePapersControllersAreItsRows) {
  // Sec. V-A: the baseline runs no reflex; partial all but re-grasping; full all of them
  const ReflexSwitches base = reflexes_of(ControllerKind::kBaseline);
  EXPECT_FALSE(base.collision_avoidance || base.contour_following || base.triggering ||
               base.evaluation || base.regrasp);
  const ReflexSwitches partial = reflexes_of(ControllerKind::kPartial);
  EXPECT_TRUE(partial.collision_avoidance && partial.contour_following && partial.triggering &&
              partial.evaluation);
  EXPECT_FALSE(partial.regrasp);
  EXPECT_TRUE(reflexes_of(ControllerKind::kFull).regrasp);
  EXPECT_EQ(controller_spec(ControllerKind::kBaseline).pose, NominalPose::kObjectWidth);
  EXPECT_EQ(controller_spec(ControllerKind::kFull).pose, NominalPose::kWide);
  // the paper's left-to-right order; a name not in the table sorts after it
  EXPECT_LT(controller_rank("baseline"), controller_rank("partial"));
  EXPECT_LT(controller_rank("partial"), controller_rank("full"));
  EXPECT_EQ(controller_rank("other"), static_cast<int>(controller_table().size()));
  EXPECT_DOUBLE_EQ(controller_spec(ControllerKind::kPartial).paper_area_mm2, 14530.0);
}

}  // namespace
}  // namespace rg
