// `reflexgrasp bandwidth` on a tiny configuration (2 cells, 2 controllers, one point off the
// nominal on two axes): its outputs, their agreement with the per-variant grid studies, the same
// bytes for --jobs 1 and 2, and the refusal of bad input before anything is written.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_runner.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using rg::testing::run_cli;
using rg::testing::slurp;

std::string tiny_bandwidth_args(const fs::path& out, int jobs) {
  return std::string("bandwidth --scenario ") + RG_SOURCE_DIR +
         "/scenarios/grid_cup.yaml --set 'grid.x_range=[0,0]' --set 'grid.y_range=[0,0.025]'"
         " --controllers baseline,full --controller-rates 100,300 --sensor-rates 200"
         " --latencies 0,25 --quiet --jobs " +
         std::to_string(jobs) + " --out " + out.string();
}

TEST(BandwidthStudy, TinySweepIsTheSameForAnyJobsAndMatchesItsGridStudies) {
  const fs::path a = fs::path(rg::testing::test_root()) / "bandwidth_j1";
  const fs::path b = fs::path(rg::testing::test_root()) / "bandwidth_j2";
  fs::remove_all(a);
  fs::remove_all(b);
  const auto ra = run_cli(tiny_bandwidth_args(a, 1));
  ASSERT_EQ(ra.code, 0) << ra.err;
  const auto rb = run_cli(tiny_bandwidth_args(b, 2));
  ASSERT_EQ(rb.code, 0) << rb.err;

  // the nominal point runs once and serves both axes; 300 Hz and 0 ms are it
  for (const char* v : {"nominal", "controller_100Hz", "latency_25ms"}) {
    for (const char* f : {"trials.csv", "summary.json"}) {
      ASSERT_TRUE(fs::exists(a / v / f)) << v << "/" << f;
      EXPECT_EQ(slurp((a / v / f).string()), slurp((b / v / f).string())) << v << "/" << f;
    }
  }
  EXPECT_FALSE(fs::exists(a / "controller_300Hz"));
  for (const char* f : {"bandwidth.csv", "bandwidth.json", "bandwidth.svg"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_EQ(slurp((a / f).string()), slurp((b / f).string())) << f;
  }
  EXPECT_TRUE(fs::exists(a / "bandwidth.png"));

  // every area in bandwidth.json is its variant's grid study's
  const auto json = nlohmann::json::parse(slurp((a / "bandwidth.json").string()));
  ASSERT_EQ(json["axes"]["controller_hz"].size(), 2u);
  ASSERT_EQ(json["axes"]["sensor_hz"].size(), 1u);
  ASSERT_EQ(json["axes"]["latency_ms"].size(), 2u);
  EXPECT_EQ(json["axes"]["controller_hz"][1]["variant"], "nominal");
  EXPECT_EQ(json["axes"]["latency_ms"][0]["variant"], "nominal");
  for (const auto& [axis, points] : json["axes"].items()) {
    for (const auto& p : points) {
      const auto grid = nlohmann::json::parse(
          slurp((a / p["variant"].get<std::string>() / "summary.json").string()));
      for (const char* c : {"baseline", "full"}) {
        EXPECT_EQ(p["area_mm2"][c].get<double>(), grid["controllers"][c]["area_mm2"].get<double>())
            << axis << " " << p["value"] << " " << c;
      }
    }
  }
  // the variant's scenario is what its name says
  const std::string yaml = slurp((a / "latency_25ms" / "scenario.yaml").string());
  EXPECT_NE(yaml.find("tof_latency: 0.025"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("force_latency: 0.025"), std::string::npos) << yaml;

  // a second run resumes: nothing left to run, the same outputs
  const std::string before = slurp((a / "bandwidth.json").string());
  const auto again = run_cli(tiny_bandwidth_args(a, 2));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("speed: 0 trials"), std::string::npos) << again.out;
  EXPECT_EQ(slurp((a / "bandwidth.json").string()), before);
}

TEST(BandwidthStudy, ApproachSpeedsCrossEveryPointAndKeepTheScenariosOwnNames) {
  const fs::path a = fs::path(rg::testing::test_root()) / "bandwidth_speeds";
  fs::remove_all(a);
  const auto r = run_cli(std::string("bandwidth --scenario ") + RG_SOURCE_DIR +
                         "/scenarios/grid_cup.yaml --set 'grid.x_range=[0,0]' --set "
                         "'grid.y_range=[0,0]' --controllers full --controller-rates 100,300 "
                         "--sensor-rates 200 --latencies 0 --approach-speeds 1,0.25 --quiet "
                         "--jobs 2 --out " +
                         a.string());
  ASSERT_EQ(r.code, 0) << r.err;
  // the scenario's 0.25 m/s keeps the one-axis names; 1 m/s is its own variant of each point
  for (const char* v :
       {"nominal", "controller_100Hz", "speed_1mps", "speed_1mps_controller_100Hz"}) {
    EXPECT_TRUE(fs::exists(a / v / "summary.json")) << v;
  }
  const std::string yaml = slurp((a / "speed_1mps_controller_100Hz" / "scenario.yaml").string());
  EXPECT_NE(yaml.find("approach_speed: 1\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("controller_hz: 100\n"), std::string::npos) << yaml;
  const auto json = nlohmann::json::parse(slurp((a / "bandwidth.json").string()));
  ASSERT_EQ(json["axes"]["controller_hz"].size(), 4u);  // 2 rates x 2 speeds, slowest first
  EXPECT_EQ(json["axes"]["controller_hz"][0]["approach_speed_m_s"], 0.25);
  EXPECT_EQ(json["axes"]["controller_hz"][1]["approach_speed_m_s"], 1.0);
  // each line's knee is one of its speeds
  for (const char* line : {"100 Hz", "300 Hz"}) {
    const double knee = json["knees"]["controller_hz"]["full"][line].get<double>();
    EXPECT_TRUE(knee == 0.25 || knee == 1.0) << line << " " << knee;
  }
}

TEST(BandwidthStudy, BadInputIsOneLineAndWritesNothing) {
  const fs::path out = fs::path(rg::testing::test_root()) / "bandwidth_bad";
  fs::remove_all(out);
  std::string base = std::string("bandwidth --scenario ") + RG_SOURCE_DIR +
                     "/scenarios/grid_cup.yaml --quiet --out " + out.string();
  for (const std::string& bad :
       {std::string(" --controller-rates 0"), std::string(" --controller-rates 5000"),
        std::string(" --latencies -10"), std::string(" --approach-speeds 0")}) {
    const auto r = run_cli(base + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

}  // namespace
