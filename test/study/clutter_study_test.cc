// The clutter study end to end through the CLI, at CI size: it makes its attempts, its summary
// agrees with its rows, and a detector that sees nothing ends the run cleanly.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli_runner.h"
#include "support/file_text.h"

namespace rg {
namespace {

using rg::testing::run_cli;
using rg::testing::slurp;
using rg::testing::test_temp_path;

std::vector<std::vector<std::string>> read_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(slurp(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

TEST(ClutterStudy, ShortRunMakesItsAttemptsAndReportsARate) {
  const std::string out = test_temp_path("_out");
  std::filesystem::remove_all(out);
  // two scenes of two attempts on two threads
  const auto r = run_cli("clutter --scenario " + std::string(RG_SOURCE_DIR) +
                         "/scenarios/clutter_shelf.yaml --attempts 4 --jobs 2 --set "
                         "clutter.episode_attempts=2 --quiet --out " +
                         out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Table II"), std::string::npos);
  const auto rows = read_rows(out + "/trials.csv");
  ASSERT_EQ(rows.size(), 5u);  // header + 4 attempts
  const auto& header = rows[0];
  auto col = [&](const char* name) {
    return static_cast<int>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  int successes = 0, carries_struck = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size()) << i;
    EXPECT_EQ(rows[i][col("scene")], std::to_string((i - 1) / 2));  // scene order, any --jobs
    successes += rows[i][col("success")] == "1";
    // (no bound on target_error_mm here: in clutter a box also holds its occluders, so the
    // error is what it is; the alone-on-the-shelf bound is in clutter_vision_test)
    EXPECT_TRUE(rows[i][col("object")] == "none" || !rows[i][col("target_error_mm")].empty());
    // every path of these attempts was planned inside the workspace and kept out of the shelf
    // until the approach: nothing ran unreachable, nothing held the arm
    EXPECT_EQ(rows[i][col("arm_plans_unreachable")], "0") << i;
    EXPECT_EQ(rows[i][col("arm_ik_held")], "0") << i;
    // an object that was never lifted was not carried into anything
    const std::string struck = rows[i][col("carry_struck")];
    EXPECT_FALSE(struck.empty()) << i;
    if (rows[i][col("pick_s")].empty()) {
      EXPECT_EQ(struck, "none") << i;
    }
    carries_struck += struck != "none";
    const std::string transit = rows[i][col("transit")];
    EXPECT_TRUE(transit == "joint_over" || transit == "joint" || transit == "line") << transit;
  }
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["attempts"], 4);
  EXPECT_EQ(summary["successes"], successes);
  EXPECT_EQ(summary["counted"]["carries_struck"], carries_struck);
  EXPECT_DOUBLE_EQ(summary["success_rate"].get<double>(), successes / 4.0);
  int per_object = 0;
  for (const auto& [name, o] : summary["per_object"].items())
    per_object += o["attempts"].get<int>();
  EXPECT_EQ(per_object, 4);
  EXPECT_EQ(summary["paper"]["attempts"], 117);
  // every picture is taken with the arm back at its camera-clear pose: no robot pixel in a box
  EXPECT_EQ(summary["counted"]["arm_pixels_in_detection_boxes"], 0);
}

TEST(ClutterStudy, ADetectorThatSeesNothingEndsCleanlyWithZeroAttempts) {
  const std::string out = test_temp_path("_out");
  std::filesystem::remove_all(out);
  const auto r = run_cli("clutter --scenario " + std::string(RG_SOURCE_DIR) +
                         "/scenarios/clutter_shelf.yaml --attempts 5 --set clutter.miss_rate=1 "
                         "--set clutter.false_positives=0 --quiet --out " +
                         out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("no grasp attempt was made"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("no detection in 3 images in a row"), std::string::npos) << r.out;
  EXPECT_EQ(read_rows(out + "/trials.csv").size(), 1u);  // the header only
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["attempts"], 0);
  EXPECT_EQ(summary["success_rate"], 0.0);
}

TEST(ClutterStudy, UnknownCameraIsAOneLineError) {
  const auto r = run_cli("clutter --scenario " + std::string(RG_SOURCE_DIR) +
                         "/scenarios/clutter_shelf.yaml --set clutter.camera=nope --out " +
                         test_temp_path("_out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("clutter.camera"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace rg
