#include "results/study_summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "core/error.h"
#include "nested_rows.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

StudyInfo grid_info() {
  StudyInfo info;
  info.scenario = "scenarios/grid_cup.yaml";
  info.seed = 7;
  info.step_mm = 12.5;
  info.ix_min = info.iy_min = -10;
  info.ix_max = info.iy_max = 10;
  info.nominal_x_m = 0.55;
  info.controllers = {"baseline", "partial", "full"};
  return info;
}

using rg::testing::fresh_dir;
using rg::testing::nested_rows;
using rg::testing::slurp;

TEST(StudySummary, AreasAndIncreasesMatchTheHandCount) {
  const StudyInfo info = grid_info();
  const StudySummary s = summarize_study(nested_rows(info, 72, 93, 112), info);
  ASSERT_EQ(s.controllers.size(), 3u);
  EXPECT_DOUBLE_EQ(s.cell_area_mm2, 156.25);
  EXPECT_DOUBLE_EQ(s.find("baseline")->area_mm2, 11250.0);
  EXPECT_DOUBLE_EQ(s.find("partial")->area_mm2, 14531.25);
  EXPECT_DOUBLE_EQ(s.find("full")->area_mm2, 17500.0);
  EXPECT_EQ(s.find("full")->successes, 112);
  EXPECT_EQ(s.find("full")->trials, 441);
  ASSERT_EQ(s.increases.size(), 3u);
  EXPECT_EQ(s.increases[0].key, "partial_over_baseline");
  EXPECT_NEAR(s.increases[0].pct, 29.1667, 1e-3);
  EXPECT_NEAR(s.increases[1].pct, 55.5556, 1e-3);
  EXPECT_NEAR(s.increases[2].pct, 20.4301, 1e-3);
  for (const ControllerSummary& c : s.controllers) {
    EXPECT_TRUE(c.bounded) << c.name;
    EXPECT_TRUE(c.complete) << c.name;
    int outcomes = 0;
    for (int n : c.outcome_counts) outcomes += n;
    EXPECT_EQ(outcomes, c.trials);
    EXPECT_EQ(c.outcome_counts[static_cast<int>(TrialOutcome::kSuccess)], c.successes);
  }
  // successes are k = 0..71 with time 1 + 0.001 k
  EXPECT_NEAR(s.find("baseline")->mean_time_to_grasp_s, 1.0355, 1e-9);

  const auto j = summary_to_json(s);
  EXPECT_EQ(j["controllers"]["partial"]["area_mm2"].get<double>(), 14531.25);
  EXPECT_EQ(j["controllers"]["partial"]["successes"].get<int>(), 93);
  EXPECT_EQ(j["controllers"]["partial"]["trials"].get<int>(), 441);
  EXPECT_EQ(j["increase_pct"]["partial_over_baseline"].get<double>(), 29.17);
  EXPECT_EQ(j["increase_pct"]["full_over_baseline"].get<double>(), 55.56);
  EXPECT_EQ(j["increase_pct"]["full_over_partial"].get<double>(), 20.43);
  EXPECT_EQ(j["paper"]["area_mm2"]["partial"].get<double>(), 14530.0);
  EXPECT_EQ(j["paper"]["increase_pct"]["full_over_partial"].get<double>(), 20.4);
}

TEST(StudySummary, BorderSuccessMeansNotBounded) {
  const StudyInfo info = grid_info();
  std::vector<TrialRecord> rows = nested_rows(info, 72, 93, 112);
  for (TrialRecord& r : rows) {
    if (r.controller == "full" && r.ix == info.ix_max && r.iy == 0) {
      r.success = true;
      r.outcome = TrialOutcome::kSuccess;
    }
  }
  const StudySummary s = summarize_study(rows, info);
  EXPECT_TRUE(s.find("partial")->bounded);
  EXPECT_FALSE(s.find("full")->bounded);
  EXPECT_EQ(s.find("full")->border_successes, 1);
  EXPECT_FALSE(summary_to_json(s)["controllers"]["full"]["bounded"].get<bool>());
}

TEST(StudySummary, IncreasesNeedBothControllers) {
  StudyInfo info = grid_info();
  info.controllers = {"baseline", "full"};
  std::vector<TrialRecord> rows = nested_rows(info, 72, 93, 112);
  std::erase_if(rows, [](const TrialRecord& r) { return r.controller == "partial"; });
  const StudySummary s = summarize_study(rows, info);
  EXPECT_FALSE(s.increases[0].valid);
  EXPECT_TRUE(s.increases[1].valid);
  EXPECT_FALSE(s.increases[2].valid);
  EXPECT_TRUE(summary_to_json(s)["increase_pct"]["partial_over_baseline"].is_null());

  // a baseline with no success gives no ratio either
  rows = nested_rows(info, 0, 93, 112);
  EXPECT_FALSE(summarize_study(rows, grid_info()).increases[1].valid);
}

TEST(StudySummary, RepeatedOrForeignCellIsAConfigError) {
  const StudyInfo info = grid_info();
  std::vector<TrialRecord> rows = nested_rows(info, 72, 93, 112);
  rows.push_back(rows[5]);
  EXPECT_THROW(summarize_study(rows, info), ConfigError);
  rows.pop_back();
  rows[5].ix = 11;
  EXPECT_THROW(summarize_study(rows, info), ConfigError);
}

TEST(StudySummary, JsonIsByteIdenticalForAnyRowOrder) {
  const StudyInfo info = grid_info();
  std::vector<TrialRecord> rows = nested_rows(info, 72, 93, 112);
  const fs::path a = fresh_dir("a"), b = fresh_dir("b");
  write_summary_json(summarize_study(rows, info), a.string());
  std::mt19937 rng(3);
  std::shuffle(rows.begin(), rows.end(), rng);
  write_summary_json(summarize_study(rows, info), b.string());
  const std::string ja = slurp(a / "summary.json");
  EXPECT_FALSE(ja.empty());
  EXPECT_EQ(ja, slurp(b / "summary.json"));
  EXPECT_FALSE(rg::testing::temp_file_left(a / "summary.json"));
  // fixed key order: the result keys (docs/design.md, "Results") come first in each controller
  EXPECT_LT(ja.find("\"area_mm2\""), ja.find("\"successes\""));
  EXPECT_LT(ja.find("\"controllers\""), ja.find("\"increase_pct\""));
  fs::remove_all(a);
  fs::remove_all(b);
}

// what print_summary_table writes
std::string printed_table(const StudySummary& s) {
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* f = open_memstream(&buf, &len);
  print_summary_table(f, s);
  std::fclose(f);
  std::string text(buf, len);
  std::free(buf);
  return text;
}

TEST(StudySummary, TablePrintsOursBesideThePaper) {
  const StudyInfo info = grid_info();
  const StudySummary s = summarize_study(nested_rows(info, 72, 93, 112), info);
  const std::string text = printed_table(s);
  EXPECT_NE(text.find("14531.25"), std::string::npos) << text;
  EXPECT_NE(text.find("14530"), std::string::npos) << text;
  EXPECT_NE(text.find("+55.6%"), std::string::npos) << text;
}

}  // namespace
}  // namespace rg

namespace rg {
namespace {

TrialRecord faulted(int cell, const std::string& fault, double grip, int violations) {
  TrialRecord r;
  r.controller = "full";
  r.cell = cell;
  r.ix = cell;
  r.outcome = fault.empty() ? TrialOutcome::kMissed : TrialOutcome::kSimFault;
  r.fault = fault;
  r.peak_grip_force = grip;
  r.command_violations = violations;
  return r;
}

TEST(StudySummary, SimFaultsAreCountedByWarningAndLeftOutOfTheForces) {
  const StudyInfo info = grid_info();
  const std::vector<TrialRecord> rows = {
      faulted(0, "mjWARN_BADQACC (bad qacc) at t=0.001000 s", 900.0, 0),
      faulted(1, "mjWARN_BADQACC (bad qacc) at t=2.500000 s", 0.0, 0),
      faulted(2, "mjWARN_CONTACTFULL (contact list full) at t=1.000000 s", 0.0, 0),
      faulted(3, "non-finite arm command", 0.0, 2), faulted(4, "", 12.5, 3)};
  const StudySummary s = summarize_study(rows, info);
  const ControllerSummary* full = s.find("full");
  ASSERT_NE(full, nullptr);
  EXPECT_EQ(full->sim_faults, 4);
  const std::vector<std::pair<std::string, int>> expected = {
      {"mjWARN_BADQACC", 2}, {"mjWARN_CONTACTFULL", 1}, {"non-finite arm command", 1}};
  EXPECT_EQ(full->sim_fault_warnings, expected);
  EXPECT_DOUBLE_EQ(full->peak_grip_force_max_n, 12.5);  // the faulted trial's 900 N is not physics
  EXPECT_EQ(full->command_violations, 5);
  const nlohmann::ordered_json j = summary_to_json(s);
  EXPECT_EQ(j["controllers"]["full"]["sim_faults"], 4);
  EXPECT_EQ(j["controllers"]["full"]["sim_fault_warnings"]["mjWARN_BADQACC"], 2);
  EXPECT_EQ(j["controllers"]["baseline"]["sim_faults"], 0);
}

TEST(StudySummary, WireClampsAreSummedByKindPrintedAndWritten) {
  const StudyInfo info = grid_info();
  std::vector<TrialRecord> rows = {faulted(0, "", 1.0, 0), faulted(1, "", 1.0, 0),
                                   faulted(2, "", 1.0, 0)};
  rows[0].wire_clamps = {0, 0, 800, 0, 0};
  rows[2].wire_clamps = {1, 0, 12, 0, 0};
  const StudySummary s = summarize_study(rows, info);
  const ControllerSummary* full = s.find("full");
  ASSERT_NE(full, nullptr);
  EXPECT_EQ(full->wire_clamps[hw::ClampKind::kFingerTorque], 812u);
  EXPECT_EQ(full->wire_clamps[hw::ClampKind::kArmTorque], 1u);
  EXPECT_EQ(full->wire_clamps.total(), 813u);
  EXPECT_EQ(full->wire_clamp_trials, 2);
  const nlohmann::ordered_json j = summary_to_json(s);
  EXPECT_EQ(j["controllers"]["full"]["wire_clamps"]["finger_tau"], 812);
  EXPECT_EQ(j["controllers"]["full"]["wire_clamps"]["pos_vel"], 0);
  EXPECT_EQ(j["controllers"]["full"]["wire_clamp_trials"], 2);
  EXPECT_EQ(j["controllers"]["baseline"]["wire_clamps"]["finger_tau"], 0);
  const std::string text = printed_table(s);
  EXPECT_NE(text.find("note: full: the wire clamped 813 command fields in 2 trials (arm_tau 1, "
                      "finger_tau 812"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("note: baseline: the wire clamped"), std::string::npos) << text;
}

}  // namespace
}  // namespace rg
