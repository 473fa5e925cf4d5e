// A controller variant is one row of the controller table (control/controller_table.h): a fourth
// controller added there, and nowhere else, is a value of the scenario's keys, runs through a grid
// study, has its rows in trials.csv, its area in summary.json and its panel in the figure.
//
// add_controller grows a process-wide table, so the test runs in a child process of its own
// (gtest's "threadsafe" death-test style re-executes this binary for the one test): whichever way
// the binary is run, no other test sees a fourth controller.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "control/controller_table.h"
#include "core/error.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "study/grid_study.h"
#include "support/file_text.h"
#include "support/temp_dir.h"
#include "trial/controller_factory.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

// The ablation a researcher asks first: the potential fields of the wide pose alone, closed at
// the target as the baseline closes (no early trigger, no evaluation, no re-grasp).
ControllerSpec fields_only() {
  ControllerSpec c{};
  c.name = "fields";
  c.reflexes.collision_avoidance = true;
  c.reflexes.contour_following = true;
  c.pose = NominalPose::kWide;
  c.set_colour = {0.95, 0.75, 0.40};
  c.line_colour = {0.85, 0.55, 0.10};
  c.paper_area_mm2 = 0.0;  // not in the paper
  return c;
}

// Everything the child checks; each failed fact is one line of the returned text.
std::string check_a_fourth_controller() {
  std::ostringstream failed;
  auto expect = [&](bool fact, const std::string& what) {
    if (!fact) failed << what << "\n";
  };

  const ControllerKind kind = add_controller(fields_only());
  expect(controller_names() == std::vector<std::string>{"baseline", "partial", "full", "fields"},
         "controller_names() lists the new row last");
  expect(controller_rank("fields") == 3, "its rank is its index");
  expect(controller_kind("fields") == kind && std::string(to_string(kind)) == "fields",
         "its name and kind map to each other");
  bool refused = false;
  try {
    add_controller(fields_only());
  } catch (const ConfigError&) {
    refused = true;
  }
  expect(refused, "a second row of the same name is refused");

  // the scenario's keys take it by name, and the controller built from it runs its switches
  Scenario s = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml",
                             {"controller.kind=fields", "grid.controllers=baseline,fields",
                              "grid.step=0.025", "grid.x_range=[0,0]", "grid.y_range=[0,0.025]"});
  expect(s.controller.kind == "fields", "controller.kind=fields is accepted");
  const GraspControllerConfig config = make_controller_config(s, kind);
  expect(
      config.reflexes.contour_following && !config.reflexes.triggering && !config.reflexes.regrasp,
      "make_controller_config runs the row's reflex switches");

  const fs::path dir = rg::testing::fresh_dir("fields");
  GridStudyOptions o;
  o.scenario_name = "grid_cup.yaml";
  o.out_dir = dir.string();
  o.progress = false;
  const GridStudyReport report = run_grid_study(s, o);
  expect(report.trials_run == 4,
         "2 cells x 2 controllers ran, got " + std::to_string(report.trials_run));

  std::map<std::string, int> rows, successes;
  for (const TrialRecord& r : read_trials_csv((dir / "trials.csv").string())) {
    ++rows[r.controller];
    successes[r.controller] += r.success ? 1 : 0;
  }
  expect(rows["fields"] == 2, "trials.csv holds the variant's 2 rows");
  const nlohmann::json summary = nlohmann::json::parse(rg::testing::slurp(dir / "summary.json"));
  expect(
      summary["controllers"].contains("fields") &&
          summary["controllers"]["fields"]["area_mm2"].get<double>() == successes["fields"] * 625.0,
      "summary.json has the variant's area from its rows");
  expect(!summary["paper"]["area_mm2"].contains("fields"), "the paper gives no area for it");
  expect(fs::file_size(dir / "grid.png") > 0, "the figure was drawn");
  return failed.str();
}

TEST(ControllerVariant, AFourthControllerInTheTableRunsThroughAGridStudy) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        std::string failed;
        try {
          failed = check_a_fourth_controller();
        } catch (const std::exception& e) {
          failed = std::string("threw: ") + e.what();
        }
        std::fputs(failed.c_str(), stderr);
        std::exit(failed.empty() ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace rg
