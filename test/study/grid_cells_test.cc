// GridCells: the grid's cells made from their index, so a study of millions of cells allocates
// nothing per cell before it runs (docs/cli.md "Bad input", issue 14 item 7).

#include <gtest/gtest.h>

#include <cmath>

#include "study/grid_study.h"
#include "support/allocation_counter.h"

namespace rg {
namespace {

TEST(GridCells, CellsByIndexAreTheStudysRowMajorOrder) {
  GridConfig g;  // the default study: x -200..100 mm, y -100..100 mm, 12.5 mm
  const GridCells cells(g);
  ASSERT_EQ(cells.size(), 25u * 17u);
  int cell = 0;
  for (int iy = -8; iy <= 8; ++iy) {
    for (int ix = -16; ix <= 8; ++ix, ++cell) {
      const GridCellSpec c = cells.at(static_cast<std::size_t>(cell));
      EXPECT_EQ(c.cell, cell);
      EXPECT_EQ(c.ix, ix);
      EXPECT_EQ(c.iy, iy);
      EXPECT_DOUBLE_EQ(c.dx, ix * g.step);
      EXPECT_DOUBLE_EQ(c.dy, iy * g.step);
      GridCellSpec found;
      ASSERT_TRUE(cells.find(ix, iy, &found));
      EXPECT_EQ(found.cell, cell);
    }
  }
  GridCellSpec outside;
  EXPECT_FALSE(cells.find(9, 0, &outside));
  EXPECT_FALSE(cells.find(0, -9, &outside));
}

TEST(GridCells, AMillionCellGridAllocatesNothing) {
  GridConfig g;
  g.step = 0.001;
  g.x_range = {-1.0, 1.0};
  g.y_range = {-1.0, 1.0};
  const test::CountAllocations allocations;
  const GridCells cells(g);
  const GridCellSpec last = cells.at(cells.size() - 1);
  EXPECT_EQ(allocations.count(), 0);
  EXPECT_EQ(cells.size(), 2001u * 2001u);
  EXPECT_EQ(last.ix, 1000);
  EXPECT_EQ(last.iy, 1000);
}

}  // namespace
}  // namespace rg
