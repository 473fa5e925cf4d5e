// The CI gate of docs/grid-study.md "Gating CI on a study": a study judged by `grid --expect`
// against a kept summary.json exits 0 while its areas hold and 3 with one stderr line when one
// moved; a finished study is judged again without a trial (resume), and the JUnit and Markdown
// reports are written either way.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli_runner.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using rg::testing::CliResult;
using rg::testing::run_cli;
using rg::testing::slurp;

// two cells (ix -1 and 0, iy 0) of the full controller, as cli_test's replay
std::string two_cell_study(const std::string& dir) {
  return "grid --scenario " + std::string(RG_SOURCE_DIR) +
         "/scenarios/grid_cup.yaml --set grid.step=0.05 --set 'grid.x_range=[-0.05,0.0]' --set "
         "'grid.y_range=[0.0,0.0]' --controllers full --quiet --out " +
         dir;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(GridGate, AKeptSummaryPassesAMovedAreaExitsThreeAndTheReportsSayWhich) {
  const std::string dir = rg::testing::test_temp_path("_study");
  fs::remove_all(dir);
  const std::string md = rg::testing::test_temp_path("_summary.md");
  const CliResult first = run_cli(two_cell_study(dir) + " --summary-md " + md);
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_NE(slurp(md).find("| full |"), std::string::npos) << slurp(md);

  // the study's own summary as the reference: judged again after a resume (no trial runs)
  const std::string ref = rg::testing::test_temp_path("_ref.json");
  write(ref, slurp(dir + "/summary.json"));
  const std::string junit_ok = rg::testing::test_temp_path("_ok.xml");
  const CliResult same = run_cli(two_cell_study(dir) + " --expect " + ref + " --junit " + junit_ok);
  EXPECT_EQ(same.code, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("expect: full: "), std::string::npos) << same.out;
  EXPECT_NE(same.out.find(": ok\n"), std::string::npos) << same.out;
  EXPECT_NE(slurp(junit_ok).find("failures=\"0\""), std::string::npos) << slurp(junit_ok);

  // a reference two cells larger: the area moved beyond the default tolerance of one cell
  std::string moved = slurp(ref);
  const std::size_t at = moved.find("\"successes\": ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t digits = at + std::string("\"successes\": ").size();
  const int successes = std::stoi(moved.substr(digits));
  moved.replace(digits, std::to_string(successes).size(), std::to_string(successes + 2));
  write(ref, moved);
  const std::string junit_moved = rg::testing::test_temp_path("_moved.xml");
  const CliResult judged =
      run_cli(two_cell_study(dir) + " --expect " + ref + " --junit " + junit_moved);
  EXPECT_EQ(judged.code, 3) << judged.out << judged.err;
  EXPECT_EQ(rg::testing::line_count(judged.err), 1) << judged.err;
  EXPECT_NE(judged.err.find("reflexgrasp: expect: 1 of the areas moved beyond 1 cells of " + ref),
            std::string::npos)
      << judged.err;
  EXPECT_NE(judged.out.find("-2 cells: MOVED"), std::string::npos) << judged.out;
  EXPECT_NE(slurp(junit_moved).find("failures=\"1\""), std::string::npos) << slurp(junit_moved);
  // --tolerance 2 lets the same move pass
  const CliResult tolerant = run_cli(two_cell_study(dir) + " --expect " + ref + " --tolerance 2");
  EXPECT_EQ(tolerant.code, 0) << tolerant.out << tolerant.err;
}

TEST(GridGate, AMissingReferenceOrAnExistingReportIsRefusedBeforeAnyTrial) {
  const std::string dir = rg::testing::test_temp_path("_study");
  fs::remove_all(dir);
  const CliResult missing = run_cli(two_cell_study(dir) + " --expect " + dir + "_none.json");
  EXPECT_EQ(missing.code, 2) << missing.err;
  EXPECT_NE(missing.err.find("--expect"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir + "/trials.csv"));
  // a reference of another grid is refused before the first trial, not after the study
  const std::string other = rg::testing::test_temp_path("_other.json");
  write(other,
        "{\"grid\": {\"step_mm\": 12.5, \"ix\": [-1, 0], \"iy\": [0, 0]}, "
        "\"controllers\": {\"full\": {\"successes\": 1, \"bounded\": true}}}");
  const CliResult another = run_cli(two_cell_study(dir) + " --expect " + other);
  EXPECT_EQ(another.code, 2) << another.err;
  EXPECT_NE(another.err.find("a 12.5 mm grid, this study's is 50 mm"), std::string::npos)
      << another.err;
  EXPECT_FALSE(fs::exists(dir + "/trials.csv"));
  const std::string report = rg::testing::test_temp_path("_exists.xml");
  write(report, "keep me\n");
  const CliResult exists = run_cli(two_cell_study(dir) + " --junit " + report);
  EXPECT_EQ(exists.code, 2) << exists.err;
  EXPECT_NE(exists.err.find("--junit"), std::string::npos) << exists.err;
  EXPECT_EQ(slurp(report), "keep me\n");
  EXPECT_FALSE(fs::exists(dir + "/trials.csv"));
}

}  // namespace
