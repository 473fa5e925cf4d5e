// `reflexgrasp prob` on a tiny configuration (2 cells, 2 controllers, 3 repeats): the map's
// summary agrees with its rows and the rows with the repeats' trials.csv, each repeat draws its
// own variation, and --jobs 1 and 2 give the same bytes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "results/trial_csv.h"
#include "support/cli_runner.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using rg::testing::run_cli;
using rg::testing::slurp;

std::string tiny_prob_args(const fs::path& out, int jobs) {
  return std::string("prob --scenario ") + RG_SOURCE_DIR +
         "/scenarios/grid_cup.yaml --set 'grid.x_range=[0,0]' --set 'grid.y_range=[0,0.025]'"
         " --controllers baseline,full --repeats 3 --quiet --jobs " +
         std::to_string(jobs) + " --out " + out.string();
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream l(line);
    for (std::string x; std::getline(l, x, ',');) f.push_back(x);
    rows.push_back(f);
  }
  return rows;
}

TEST(ProbabilityStudy, SummaryAgreesWithItsRowsAndAnyJobsGiveTheSameBytes) {
  // the test's own names: two runs of the suite at once (two worktrees) never share them
  const fs::path a = fs::path(rg::testing::test_temp_path("_j1"));
  const fs::path b = fs::path(rg::testing::test_temp_path("_j2"));
  fs::remove_all(a);
  fs::remove_all(b);
  const auto ra = run_cli(tiny_prob_args(a, 1));
  ASSERT_EQ(ra.code, 0) << ra.err;
  const auto rb = run_cli(tiny_prob_args(b, 2));
  ASSERT_EQ(rb.code, 0) << rb.err;
  for (const char* f : {"prob_cells.csv", "prob_summary.json", "prob.svg", "repeat_00/trials.csv",
                        "repeat_02/trials.csv"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_EQ(slurp((a / f).string()), slurp((b / f).string())) << f;
  }

  // the rows against the repeats' trials
  std::map<std::pair<std::string, int>, std::pair<int, int>> from_trials;  // (trials, successes)
  for (const char* rep : {"repeat_00", "repeat_01", "repeat_02"}) {
    for (const rg::TrialRecord& r : rg::read_trials_csv((a / rep / "trials.csv").string())) {
      auto& t = from_trials[{r.controller, r.cell}];
      ++t.first;
      t.second += r.success ? 1 : 0;
    }
  }
  const auto json = nlohmann::json::parse(slurp((a / "prob_summary.json").string()));
  const double cell_area = json["cell_area_mm2"];
  EXPECT_EQ(cell_area, 625.0);
  std::map<std::string, double> sum_p;
  std::map<std::string, int> successes;
  const auto rows = csv_rows(slurp((a / "prob_cells.csv").string()));
  ASSERT_EQ(rows.size(), 4u);  // 2 controllers x 2 cells
  for (const auto& f : rows) {
    const std::string c = f[0];
    const int cell = std::stoi(f[1]), n = std::stoi(f[6]), k = std::stoi(f[7]);
    const double p = std::stod(f[8]), lo = std::stod(f[9]), hi = std::stod(f[10]);
    EXPECT_EQ(n, 3);
    EXPECT_EQ((from_trials[{c, cell}].first), n);
    EXPECT_EQ((from_trials[{c, cell}].second), k);
    EXPECT_NEAR(p, static_cast<double>(k) / n, 1e-6);
    EXPECT_LE(lo, p);
    EXPECT_GE(hi, p);
    sum_p[c] += p;
    successes[c] += k;
  }
  for (const char* c : {"baseline", "full"}) {
    const auto& e = json["controllers"][c];
    EXPECT_NEAR(e["expected_area_mm2"].get<double>(), sum_p[c] * cell_area, 0.01) << c;
    EXPECT_EQ(e["successes"].get<int>(), successes[c]) << c;
    EXPECT_EQ(e["trials"].get<int>(), 6) << c;
    // the expected area is the mean of the repeats' areas, inside its interval
    double mean = 0;
    for (const auto& x : e["repeat_areas_mm2"]) mean += x.get<double>() / 3.0;
    EXPECT_NEAR(e["expected_area_mm2"].get<double>(), mean, 0.01) << c;
    EXPECT_LE(e["area_ci95_mm2"][0].get<double>(), mean + 0.01);
    EXPECT_GE(e["area_ci95_mm2"][1].get<double>(), mean - 0.01);
  }

  // each repeat its own seed and frictions, every one with the variation on
  std::set<std::string> frictions;
  for (const char* rep : {"repeat_00", "repeat_01", "repeat_02"}) {
    const std::string yaml = slurp((a / rep / "scenario.yaml").string());
    EXPECT_NE(yaml.find("placement: 0.002"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("yaw_deg: 15"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("tof_noise_std: 0.002"), std::string::npos) << yaml;
    const auto at = yaml.find("\n  friction: ");
    ASSERT_NE(at, std::string::npos);
    frictions.insert(yaml.substr(at, 20));
  }
  EXPECT_EQ(frictions.size(), 3u);
}

TEST(ProbabilityStudy, BadInputIsOneLineAndWritesNothing) {
  const fs::path out = fs::path(rg::testing::test_root()) / "prob_bad";
  fs::remove_all(out);
  const std::string base = std::string("prob --scenario ") + RG_SOURCE_DIR +
                           "/scenarios/grid_cup.yaml --quiet --out " + out.string();
  for (const std::string& bad : {std::string(" --repeats 0"), std::string(" --friction 1.0:0.6"),
                                 std::string(" --surface-friction 0.3")}) {
    const auto r = run_cli(base + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("fix"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

}  // namespace
