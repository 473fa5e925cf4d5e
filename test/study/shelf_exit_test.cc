// The clutter planner's carry via point (Goal::carry_via): the held object leaves the shelf's
// opening, clear of its front edge and inside its side walls, before it swings to the bin.

#include <gtest/gtest.h>

#include <cmath>

#include "study/clutter_planner.h"

namespace rg {
namespace {

ShelfGeometry shelf() {
  ShelfGeometry s;  // models/scenes/shelf.xml's board
  s.surface_z = 0.70;
  s.front_x = 0.30;
  s.back_x = 0.75;
  s.half_width = 0.45;
  return s;
}

constexpr std::array<double, 3> kBin = {0.02, -0.50, 0.76};

TEST(ShelfExit, TheObjectLeavesOnItsStraightLineClearOfTheFrontEdge) {
  const std::array<double, 2> via = shelf_exit({0.60, -0.10, 0.75}, kBin, 0.05, shelf());
  // 5 cm of object and the 3 cm transit margin in front of the edge
  EXPECT_NEAR(via[0], 0.22, 1e-12);
  // on the line from the target to the bin where it crosses x = 0.22
  const double t = (0.60 - 0.22) / (0.60 - 0.02);
  EXPECT_NEAR(via[1], -0.10 + t * (-0.50 + 0.10), 1e-12);
}

TEST(ShelfExit, AnObjectNearTheSideWallLeavesAsFarInsideIt) {
  // the line to the bin would cross the front plane beyond the wall's inner face less a margin
  const std::array<double, 2> via = shelf_exit({0.45, -0.40, 0.75}, kBin, 0.05, shelf());
  EXPECT_NEAR(via[1], -(0.45 - 0.05 - 0.03), 1e-12);
}

TEST(ShelfExit, AnObjectAlreadyOutOfTheShelfHasNoViaPoint) {
  const std::array<double, 2> via = shelf_exit({0.20, 0.0, 0.75}, kBin, 0.05, shelf());
  EXPECT_TRUE(std::isnan(via[0]) && std::isnan(via[1]));
}

}  // namespace
}  // namespace rg
