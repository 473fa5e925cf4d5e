// The CLI's contract for bad input: one line on stderr naming the problem, exit code 2.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/cli_runner.h"

namespace {

using rg::testing::CliResult;
using rg::testing::run_cli;

std::string write_scenario(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           name;
  std::ofstream(path) << text;
  return path;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

void expect_one_line_error(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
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

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"info", "keys", "run"}) {
    const CliResult r = run_cli(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << sub;
  }
}

}  // namespace
