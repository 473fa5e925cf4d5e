// `grid --adaptive` end to end on a strip of the study's grid (y = 0, the study's x range, 25 mm):
// every row it runs is byte-equal to the exhaustive sweep's row of that cell, the area is the
// same, a resume over the exhaustive rows runs nothing, and --shard is refused.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "study/grid_study.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

Scenario strip() {
  Scenario s = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml");
  s.grid.step = 0.025;
  s.grid.y_range = {0.0, 0.0};
  s.grid.controllers = {"partial"};
  return s;
}

GridStudyReport sweep(const Scenario& s, const fs::path& dir, bool adaptive) {
  GridStudyOptions o;
  o.scenario_name = "grid_cup.yaml";
  o.jobs = 2;
  o.out_dir = dir.string();
  o.progress = false;
  o.adaptive = adaptive;
  return run_grid_study(s, o);
}

std::map<int, std::string> rows_by_cell(const fs::path& csv) {
  std::ifstream in(csv);
  std::map<int, std::string> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto first = line.find(','), second = line.find(',', first + 1);
    rows[std::stoi(line.substr(first + 1, second - first - 1))] = line;
  }
  return rows;
}

TEST(AdaptiveGrid, RunsFewerCellsWithTheExhaustiveRowsAndArea) {
  const fs::path base = fs::path(rg::testing::test_root()) / "adaptive_strip";
  fs::remove_all(base);
  const Scenario s = strip();
  const GridStudyReport all = sweep(s, base / "exhaustive", false);
  const GridStudyReport grown = sweep(s, base / "adaptive", true);

  ASSERT_EQ(grown.adaptive.size(), 1u);
  const auto& a = grown.adaptive[0];
  EXPECT_EQ(a.cells, GridCells(s.grid).size());
  EXPECT_EQ(static_cast<int>(a.evaluated), grown.trials_run);
  EXPECT_LT(a.evaluated, a.cells) << "the strip's set is closed before the grid's ends";
  EXPECT_EQ(grown.summary.controllers[0].area_mm2, all.summary.controllers[0].area_mm2);

  const auto exhaustive = rows_by_cell(base / "exhaustive" / "trials.csv");
  const auto adaptive = rows_by_cell(base / "adaptive" / "trials.csv");
  EXPECT_EQ(adaptive.size(), a.evaluated);
  for (const auto& [cell, row] : adaptive) EXPECT_EQ(row, exhaustive.at(cell)) << "cell " << cell;

  // over the exhaustive rows it runs nothing and grows the same set
  const GridStudyReport resumed = sweep(s, base / "exhaustive", true);
  EXPECT_EQ(resumed.trials_run, 0);
  EXPECT_EQ(resumed.adaptive[0].evaluated, a.evaluated);
}

TEST(AdaptiveGrid, RefusesToBeSharded) {
  GridStudyOptions o;
  o.out_dir = (fs::path(rg::testing::test_root()) / "adaptive_shard").string();
  o.progress = false;
  o.adaptive = true;
  o.shard_index = 0;
  o.shard_count = 2;
  try {
    run_grid_study(strip(), o);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--adaptive with --shard"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(o.out_dir)) << "a refused study writes nothing";
}

}  // namespace
}  // namespace rg
