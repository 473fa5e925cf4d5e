// The adaptive sweep's flood on hand-made success sets: it runs exactly the set 8-connected to
// the nominal cell plus its closing ring, never an island, and stays inside the grid.

#include "study/adaptive_sweep.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <set>
#include <utility>

namespace rg {
namespace {

GridConfig grid_9x9() {
  GridConfig g;
  g.step = 0.01;
  g.x_range = {-0.04, 0.04};
  g.y_range = {-0.04, 0.04};
  return g;
}

// Floods `cells` with the outcome `success(ix, iy)`; returns the cells it ran.
std::set<std::pair<int, int>> flood(const GridCells& cells,
                                    const std::function<bool(int, int)>& success, int* waves) {
  AdaptiveFlood f(cells);
  std::set<std::pair<int, int>> ran;
  for (auto wave = f.next_wave(); !wave.empty(); wave = f.next_wave()) {
    for (std::size_t i : wave) {
      const GridCellSpec c = cells.at(i);
      EXPECT_TRUE(ran.insert({c.ix, c.iy}).second) << "a cell ran twice";
      f.record(i, success(c.ix, c.iy));
    }
  }
  EXPECT_EQ(f.evaluated(), ran.size());
  *waves = f.waves();
  return ran;
}

TEST(AdaptiveFlood, RunsTheSetAndItsRingOfFailuresOnly) {
  const GridCells cells(grid_9x9());
  // a plus-shaped set around the nominal cell: (0,0), (+-1,0), (0,+-1)
  auto plus = [](int ix, int iy) { return std::abs(ix) + std::abs(iy) <= 1; };
  int waves = 0;
  const auto ran = flood(cells, plus, &waves);
  // every cell within one of a success, and nothing else: the 5x5 block minus its 4 corners
  std::set<std::pair<int, int>> expected;
  for (int iy = -2; iy <= 2; ++iy) {
    for (int ix = -2; ix <= 2; ++ix) {
      if (std::abs(ix) == 2 && std::abs(iy) == 2) continue;
      expected.insert({ix, iy});
    }
  }
  EXPECT_EQ(ran, expected);
  EXPECT_EQ(waves, 2);  // the nominal 3x3, then the ring the arms of the plus add
}

TEST(AdaptiveFlood, NeverSeesAnIsland) {
  const GridCells cells(grid_9x9());
  auto set_and_island = [](int ix, int iy) { return (ix == 0 && iy == 0) || (ix == 3 && iy == 3); };
  int waves = 0;
  const auto ran = flood(cells, set_and_island, &waves);
  EXPECT_EQ(ran.size(), 9u);  // the nominal cell and its neighbours
  EXPECT_FALSE(ran.count({3, 3}));
}

TEST(AdaptiveFlood, ADiagonalNeighbourJoinsTheSet) {
  const GridCells cells(grid_9x9());
  // a diagonal chain from the nominal cell to (3,3): 8-connected, so found
  auto chain = [](int ix, int iy) { return ix == iy && ix >= 0; };
  int waves = 0;
  const auto ran = flood(cells, chain, &waves);
  EXPECT_TRUE(ran.count({3, 3}));
  EXPECT_TRUE(ran.count({4, 4}));  // the chain reaches the border: the border closes it
  for (const auto& [ix, iy] : ran) {
    EXPECT_LE(std::abs(ix), 4);
    EXPECT_LE(std::abs(iy), 4);
  }
}

TEST(AdaptiveFlood, AFailedNominalCellStillRunsItsNeighbours) {
  const GridCells cells(grid_9x9());
  // the set lies one cell off the nominal location: its neighbours find it
  auto offset = [](int ix, int iy) { return ix >= 1 && ix <= 2 && iy == 0; };
  int waves = 0;
  const auto ran = flood(cells, offset, &waves);
  EXPECT_TRUE(ran.count({2, 0}));
  EXPECT_TRUE(ran.count({3, 0}));
}

TEST(AdaptiveFlood, AllFailuresEndAfterTheFirstWave) {
  const GridCells cells(grid_9x9());
  int waves = 0;
  const auto ran = flood(
      cells, [](int, int) { return false; }, &waves);
  EXPECT_EQ(ran.size(), 9u);
  EXPECT_EQ(waves, 1);
}

}  // namespace
}  // namespace rg
