// The grid study end to end on a coarse grid (CI size): bounded sets, the paper's ordering of the
// controllers where the open hand lets the reflexes act,
// summary numbers that trials.csv reproduces, identical results for any --jobs, and a resume
// that neither loses nor repeats a trial.

#include "study/grid_study.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "results/study_verdict.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "study/grid_shards.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

using rg::testing::fresh_dir;
using rg::testing::slurp;

Scenario coarse(double step, double half_extent, bool default_ranges = false) {
  Scenario s = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml");
  s.grid.step = step;
  if (default_ranges) return s;
  s.grid.x_range = {-half_extent, half_extent};
  s.grid.y_range = {-half_extent, half_extent};
  return s;
}

GridStudyReport run_study(const Scenario& s, const fs::path& dir, int jobs) {
  GridStudyOptions o;
  o.scenario_name = "grid_cup.yaml";
  o.jobs = jobs;
  o.out_dir = dir.string();
  o.progress = false;
  return run_grid_study(s, o);
}

// The CI study at the defaults: 25 mm grid, all three controllers. Every set is closed by failures
// or by cells inside the hand at the start (the default grid is wide enough: a set on the border
// fails this test), and every number of the summary comes back from trials.csv.
TEST(GridStudy, CoarseDefaultStudyIsBoundedOnEverySide) {
  const fs::path dir = fresh_dir("grid25");
  const Scenario s = coarse(0.025, 0.0, true);  // the study's own ranges
  const GridStudyReport report = run_study(s, dir, 2);

  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  int inside = 0;
  for (const char* c : {"baseline", "partial", "full"}) {
    EXPECT_TRUE(summary["controllers"][c]["bounded"].get<bool>()) << c << ": widen grid_cup.yaml";
    EXPECT_GT(summary["controllers"][c]["area_mm2"].get<double>(), 0.0) << c;
    inside += summary["controllers"][c]["inside_hand_cells"].get<int>();
  }
  EXPECT_GT(inside, 0);  // the grid reaches back to where the hand starts

  // every number in the summary comes back from trials.csv
  std::map<std::string, int> trials, successes;
  for (const TrialRecord& r : read_trials_csv((dir / "trials.csv").string())) {
    ++trials[r.controller];
    successes[r.controller] += r.success ? 1 : 0;
  }
  const int cells = static_cast<int>(GridCells(s.grid).size());
  for (const char* c : {"baseline", "partial", "full"}) {
    EXPECT_EQ(trials[c], cells) << c;
    EXPECT_EQ(summary["controllers"][c]["trials"].get<int>(), trials[c]) << c;
    EXPECT_EQ(summary["controllers"][c]["successes"].get<int>(), successes[c]) << c;
    EXPECT_DOUBLE_EQ(summary["controllers"][c]["area_mm2"].get<double>(), successes[c] * 625.0);
  }
  EXPECT_TRUE(fs::exists(dir / "grid.png"));
  EXPECT_TRUE(fs::exists(dir / "grid.svg"));
  EXPECT_EQ(report.trials_run, 3 * cells);

  // the CI gate (docs/grid-study.md "Gating CI on a study"): no area moved by more than a cell from
  // the kept reference; a change that moves one on purpose replaces the reference with this
  // summary.json
  const std::string reference =
      std::string(RG_SOURCE_DIR) + "/test/reference/grid_cup_25mm_summary.json";
  const StudyVerdict verdict = judge_study(report.summary, slurp(reference), reference, 1);
  for (const VerdictCheck& c : verdict.checks) {
    EXPECT_TRUE(c.ok || !c.gates) << c.text << " (replace " << reference << " with "
                                  << (dir / "summary.json").string() << " if it moved on purpose)";
  }
}

// The reflexes' mechanisms in the paper's order where the open hand lets them act: with the
// fingertips 160 mm apart (pose.reflex_gap; the default is the group's demo's 112 mm, where
// beta_occlude fires on cups ahead of a tip: docs/grid-study.md, "What was changed") contour
// following widens the set over the baseline's and re-grasping widens it further (25 mm grid:
// 14375, 19375 and 20625 mm^2 when this test was written).
TEST(GridStudy, WithTheWidePoseTheReflexesOrderTheControllersAsThePaper) {
  const fs::path dir = fresh_dir("grid25wide");
  Scenario s = coarse(0.025, 0.0, true);
  s.pose.reflex_gap = 0.16;
  run_study(s, dir, 2);
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  const double baseline = summary["controllers"]["baseline"]["area_mm2"];
  const double partial = summary["controllers"]["partial"]["area_mm2"];
  const double full = summary["controllers"]["full"]["area_mm2"];
  EXPECT_GT(partial, baseline);
  EXPECT_GT(full, partial);
}

TEST(GridStudy, ResultsAreIdenticalForAnyNumberOfJobs) {
  const Scenario s = coarse(0.0375, 0.075);
  const fs::path one = fresh_dir("jobs1"), two = fresh_dir("jobs2");
  run_study(s, one, 1);
  run_study(s, two, 2);
  EXPECT_EQ(slurp(one / "trials.csv"), slurp(two / "trials.csv"));
  EXPECT_EQ(slurp(one / "summary.json"), slurp(two / "summary.json"));
}

TEST(GridStudy, ResumeRunsOnlyTheMissingTrials) {
  const Scenario s = coarse(0.0375, 0.075);
  const fs::path whole = fresh_dir("whole"), resumed = fresh_dir("resumed");
  run_study(s, whole, 2);
  // a study killed part-way: the first rows and a torn one on disk
  fs::create_directories(resumed);
  const std::string csv = slurp(whole / "trials.csv");
  std::size_t cut = 0;
  for (int line = 0; line < 1 + 20; ++line) cut = csv.find('\n', cut) + 1;
  std::ofstream(resumed / "trials.csv") << csv.substr(0, cut) << csv.substr(cut, 17);
  fs::copy_file(whole / "scenario.yaml", resumed / "scenario.yaml");
  const GridStudyReport r = run_study(s, resumed, 2);
  EXPECT_EQ(r.trials_resumed, 20);
  EXPECT_EQ(r.trials_run, r.summary.controllers.size() * 25 - 20);
  EXPECT_EQ(slurp(whole / "trials.csv"), slurp(resumed / "trials.csv"));
  EXPECT_EQ(slurp(whole / "summary.json"), slurp(resumed / "summary.json"));
}

TEST(GridStudy, ADirectoryOfAnotherScenarioIsRefused) {
  const fs::path dir = fresh_dir("other");
  Scenario s = coarse(0.05, 0.05);
  s.grid.controllers = {"baseline"};
  run_study(s, dir, 1);
  s.seed = 99;
  EXPECT_THROW(run_study(s, dir, 1), ConfigError);
}

}  // namespace
}  // namespace rg

namespace rg {
namespace {

TEST(GridStudyShards, MergedShardsEqualASingleRunByteForByte) {
  const Scenario s = coarse(0.0375, 0.075);
  const fs::path whole = fresh_dir("shard_whole");
  run_study(s, whole, 2);
  std::vector<std::string> shards;
  for (int k = 0; k < 3; ++k) {
    const fs::path dir = fresh_dir("shard_" + std::to_string(k));
    GridStudyOptions o;
    o.scenario_name = "grid_cup.yaml";
    o.out_dir = dir.string();
    o.progress = false;
    o.shard_index = k;
    o.shard_count = 3;
    run_grid_study(s, o);
    shards.push_back(dir.string());
  }
  const fs::path merged = fresh_dir("shard_merged");
  merge_grid_studies(shards, merged.string());
  for (const char* f : {"trials.csv", "summary.json", "scenario.yaml", "grid.png", "grid.svg"}) {
    EXPECT_EQ(slurp(whole / f), slurp(merged / f)) << f;
  }
  // a missing shard is refused, not silently summarized
  EXPECT_THROW(merge_grid_studies({shards[0], shards[1]}, fresh_dir("shard_bad").string()),
               ConfigError);
}

TEST(GridStudyShards, ShardSpecIsChecked) {
  EXPECT_EQ(parse_shard("1/4"), std::make_pair(1, 4));
  EXPECT_THROW(parse_shard("4/4"), ConfigError);
  EXPECT_THROW(parse_shard("1-4"), ConfigError);
  EXPECT_THROW(parse_shard("a/b"), ConfigError);
}

}  // namespace
}  // namespace rg
