// scenarios/sim_fault.yaml end to end: a scene MuJoCo cannot integrate makes every trial a
// recorded simulation fault with the warning's name, the sweep still finishes, and summary.json
// counts the faults per controller and by warning.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "study/grid_study.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

TEST(SimFaultStudy, EveryTrialIsARecordedFaultAndTheSummaryCountsThem) {
  const fs::path dir = fs::path(rg::testing::test_root()) / "sim_fault_study";
  fs::remove_all(dir);
  const Scenario s = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/sim_fault.yaml");
  GridStudyOptions o;
  o.scenario_name = "sim_fault.yaml";
  o.jobs = 2;
  o.out_dir = dir.string();
  o.progress = false;
  const GridStudyReport report = run_grid_study(s, o);

  const int cells = static_cast<int>(GridCells(s.grid).size());
  ASSERT_EQ(cells, 6);  // the scenario's 3 x 2 grid
  const std::vector<TrialRecord> rows = read_trials_csv((dir / "trials.csv").string());
  ASSERT_EQ(rows.size(), 3u * cells);  // the sweep finished every trial
  for (const TrialRecord& r : rows) {
    EXPECT_EQ(r.outcome, TrialOutcome::kSimFault) << r.controller << " cell " << r.cell;
    EXPECT_EQ(r.fault.rfind("mjWARN_BADQACC", 0), 0u) << r.fault;
    EXPECT_FALSE(r.success);
  }

  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* name : {"baseline", "partial", "full"}) {
    const auto& c = j["controllers"][name];
    EXPECT_EQ(c["sim_faults"], cells) << name;
    EXPECT_EQ(c["sim_fault_warnings"]["mjWARN_BADQACC"], cells) << name;
    EXPECT_EQ(c["outcomes"]["sim_fault"], cells) << name;
    EXPECT_EQ(c["successes"], 0) << name;
    // no trustworthy trial: the force statistics have nothing to summarize
    EXPECT_TRUE(c["peak_grip_force_max_n"].is_null()) << name;
    const ControllerSummary* sum = report.summary.find(name);
    ASSERT_NE(sum, nullptr);
    EXPECT_EQ(sum->sim_faults, cells);
  }
}

}  // namespace
}  // namespace rg
