// The CLI's contract for bad input: one line on stderr naming the problem, exit code 2.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

namespace {

using rg::testing::CliResult;
using rg::testing::line_count;
using rg::testing::run_cli;

std::string write_scenario(const std::string& name, const std::string& text) {
  const std::string path = rg::testing::test_root() + "/" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           name;
  std::ofstream(path) << text;
  return path;
}

void expect_one_line_error(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(Cli, MalformedScenario) {
  const std::string p = write_scenario("bad.yaml", "rates:\n  controller_hz: [1, 2\n");
  expect_one_line_error(run_cli("run --scenario " + p), "bad.yaml:");
}

TEST(Cli, UnknownKey) {
  const std::string p = write_scenario("unknown.yaml", "object:\n  knid: cup\n");
  expect_one_line_error(run_cli("run --scenario " + p), "unknown.yaml:2: object.knid: unknown key");
}

TEST(Cli, MissingModel) {
  const std::string p = write_scenario("nomodel.yaml", "model:\n  scene: models/scenes/x.xml\n");
  expect_one_line_error(run_cli("run --scenario " + p), "model.scene: file not found");
}

TEST(Cli, MissingScenarioFile) {
  expect_one_line_error(run_cli("run --scenario /nonexistent.yaml"), "/nonexistent.yaml");
}

TEST(Cli, UnknownOverride) {
  const std::string p = write_scenario("ok.yaml", "seed: 3\n");
  expect_one_line_error(run_cli("run --scenario " + p + " --set rates.fast=1"), "rates.fast");
}

TEST(Cli, InfoListsTheBoundary) {
  const CliResult r = run_cli("info");
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* name : {"arm_j7", "r_dip", "l_cable_pip", "tof_palm", "controller 300 Hz"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
}

TEST(Cli, InfoSavesTheComposedModelForMujocosTools) {
  const std::string path = rg::testing::test_temp_path(".xml");
  std::filesystem::remove(path);
  const CliResult r = run_cli("info --scenario " + std::string(RG_SOURCE_DIR) +
                              "/scenarios/grid_cup.yaml --save-xml " + path);
  EXPECT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(path));
  // the saved file is a model `info --model` (any MuJoCo tool) loads on its own
  const CliResult again = run_cli("info --model " + path);
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("object_free"), std::string::npos);
  expect_one_line_error(run_cli("info --save-xml /nonexistent_dir/x.xml"),
                        "/nonexistent_dir/x.xml");
}

// run --from: a cell of a finished grid study again, and its trials.csv row byte for byte
TEST(Cli, RunFromReplaysAStudysCellExactly) {
  namespace fs = std::filesystem;
  const std::string dir = rg::testing::test_temp_path("_study");
  fs::remove_all(dir);
  // two cells (ix -1 and 0, iy 0) of the full controller
  const CliResult grid = run_cli("grid --scenario " + std::string(RG_SOURCE_DIR) +
                                 "/scenarios/grid_cup.yaml --set grid.step=0.05 --set "
                                 "'grid.x_range=[-0.05,0.0]' --set 'grid.y_range=[0.0,0.0]' "
                                 "--controllers full --quiet --out " +
                                 dir);
  ASSERT_EQ(grid.code, 0) << grid.err;
  const std::string csv = rg::testing::slurp(dir + "/trials.csv");
  for (const char* cell : {"0,0", "-1,0"}) {
    const CliResult r = run_cli("run --from " + dir + " --cell " + cell + " --controller full");
    EXPECT_EQ(r.code, 0) << cell << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find("matches trials.csv"), std::string::npos) << cell << "\n" << r.out;
    EXPECT_NE(r.out.find("outcome: "), std::string::npos) << r.out;  // narrated like `run`
    // the row it prints is one of the study's, whole
    const std::size_t at = r.out.find("\nfull,");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string row = r.out.substr(at + 1, r.out.find('\n', at + 1) - at);
    EXPECT_NE(csv.find("\n" + row), std::string::npos) << row << "\nnot in\n" << csv;
  }

  // a row the replay does not give back is reported column by column, exit 1
  {
    std::string text = csv;
    const std::size_t start = text.find("\nfull,1,") + 1;
    const std::size_t end = text.find('\n', start);
    std::vector<std::string> fields;
    std::stringstream line(text.substr(start, end - start));
    for (std::string f; std::getline(line, f, ',');) fields.push_back(f);
    ASSERT_GT(fields.size(), 9u);
    fields[9] = "99.0000";  // trial_time_s
    std::string changed;
    for (std::size_t i = 0; i < fields.size(); ++i) changed += (i ? "," : "") + fields[i];
    text.replace(start, end - start, changed);
    std::ofstream(dir + "/trials.csv", std::ios::trunc) << text;
  }
  const CliResult differs = run_cli("run --from " + dir + " --cell 0,0 --controller full");
  EXPECT_EQ(differs.code, 1) << differs.out << differs.err;
  EXPECT_NE(differs.out.find("DIFFERS from trials.csv"), std::string::npos) << differs.out;
  EXPECT_NE(differs.out.find("trial_time_s: 99.0000 -> "), std::string::npos) << differs.out;

  const std::string replay = "run --from " + dir;
  expect_one_line_error(run_cli("run --from " + dir + "_none --cell 0,0 --controller full"),
                        "no such directory");
  const std::string empty = rg::testing::test_temp_path("_empty");
  fs::create_directories(empty);
  expect_one_line_error(run_cli("run --from " + empty + " --cell 0,0 --controller full"),
                        "no scenario.yaml");
  expect_one_line_error(run_cli(replay + " --cell 0x0 --controller full"), "--cell 0x0: expected");
  expect_one_line_error(run_cli(replay + " --cell 0, --controller full"), "--cell 0,: expected");
  expect_one_line_error(run_cli(replay + " --cell 1,0 --controller full"), "ix -1..0, iy 0..0");
  expect_one_line_error(run_cli(replay + " --cell=0,-1 --controller full"), "outside");
  expect_one_line_error(run_cli(replay + " --cell 0,0 --controller fastest"),
                        "--controller: controller 'fastest': unknown");
  expect_one_line_error(run_cli(replay + " --cell 0,0"), "--controller");
  expect_one_line_error(run_cli(replay + " --controller full"), "--cell");
  expect_one_line_error(run_cli(replay + " --cell 0,0 --controller full --set seed=2"),
                        "--set: not with --from");
  expect_one_line_error(run_cli("run --cell 0,0 --controller full"), "only with --from");
  fs::remove_all(dir);
  fs::remove_all(empty);
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"info", "keys", "run"}) {
    const CliResult r = run_cli(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << sub;
  }
  // run --help documents the replay of a study's cell
  const CliResult run = run_cli("run --help");
  for (const char* text : {"--from", "--cell", "--controller", "matches"}) {
    EXPECT_NE(run.out.find(text), std::string::npos) << text;
  }
}

}  // namespace
