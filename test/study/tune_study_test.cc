// `reflexgrasp tune` with a budget of a few trials on a 2-cell grid: it writes a scenario that
// `grid` accepts and whose area there is the one the tuning measured, the same bytes for --jobs 1
// and 2, and bad input refused before anything is written.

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

const std::string kTiny = " --set 'grid.x_range=[0,0]' --set 'grid.y_range=[0,0.025]'";

std::string tiny_tune_args(const fs::path& out, int jobs) {
  return std::string("tune --scenario ") + RG_SOURCE_DIR + "/scenarios/grid_cup.yaml" + kTiny +
         " --budget 6 --quiet --jobs " + std::to_string(jobs) + " --out " + out.string();
}

TEST(TuneStudy, FewTrialsWriteAScenarioGridAccepts) {
  const fs::path a = fs::path(rg::testing::test_root()) / "tune_j1";
  const fs::path b = fs::path(rg::testing::test_root()) / "tune_j2";
  fs::remove_all(a);
  fs::remove_all(b);
  const auto ra = run_cli(tiny_tune_args(a, 1));
  ASSERT_EQ(ra.code, 0) << ra.err;
  const auto rb = run_cli(tiny_tune_args(b, 2));
  ASSERT_EQ(rb.code, 0) << rb.err;
  for (const char* f : {"tuned.yaml", "tune.csv", "tune.json", "tune.svg"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_EQ(slurp((a / f).string()), slurp((b / f).string())) << f;
  }
  const auto json = nlohmann::json::parse(slurp((a / "tune.json").string()));
  EXPECT_EQ(json["evals"].get<int>(), 3);  // 6 trials of 2 cells
  EXPECT_EQ(json["params"].size(), 15u);   // Table I
  EXPECT_GE(json["best_area_mm2"].get<double>(), json["start_area_mm2"].get<double>());
  EXPECT_TRUE(fs::exists(a / "evals" / "eval_000" / "trials.csv"));
  EXPECT_TRUE(fs::exists(a / "evals" / "eval_002" / "trials.csv"));
  EXPECT_FALSE(fs::exists(a / "evals" / "eval_003"));

  // the tuned scenario runs as a grid study; on the tuning grid it gives the tuned area
  const fs::path g = fs::path(rg::testing::test_root()) / "tune_grid";
  fs::remove_all(g);
  const auto rgrid =
      run_cli("grid --scenario " + (a / "tuned.yaml").string() +
              " --set grid.step=0.025 --controllers full --quiet --out " + g.string());
  ASSERT_EQ(rgrid.code, 0) << rgrid.err;
  const auto summary = nlohmann::json::parse(slurp((g / "summary.json").string()));
  EXPECT_EQ(summary["controllers"]["full"]["area_mm2"].get<double>(),
            json["best_area_mm2"].get<double>());
  // and its trials are the best evaluation's
  const std::string best = "eval_00" + std::to_string(json["best_eval"].get<int>());
  EXPECT_EQ(slurp((g / "trials.csv").string()),
            slurp((a / "evals" / best / "trials.csv").string()));
}

TEST(TuneStudy, BadInputIsOneLineAndWritesNothing) {
  const fs::path out = fs::path(rg::testing::test_root()) / "tune_bad";
  fs::remove_all(out);
  const std::string base = std::string("tune --scenario ") + RG_SOURCE_DIR +
                           "/scenarios/grid_cup.yaml" + kTiny + " --quiet --out " + out.string();
  for (const std::string& bad :
       {std::string(" --budget 1"), std::string(" --budget 6 --params reflex.nope"),
        std::string(" --budget 6 --params object.kind"),
        std::string(" --budget 6 --algorithm simplex"),
        std::string(" --budget 6 --params reflex.d_near")}) {
    const auto r = run_cli(base + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("fix"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

}  // namespace
