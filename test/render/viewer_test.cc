// The live viewer: without a display it refuses in one line; under a virtual X server (Xvfb) it
// runs a grid study's trial, takes a screenshot that shows the scene, and ends with the study's
// own row. Also the videos' scene+hand layout and `grid --videos`.

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "results/video_cells.h"
#include "support/cli_runner.h"
#include "support/xvfb.h"

namespace rg {
namespace {

using rg::testing::CliResult;
using rg::testing::run_cli;
using rg::testing::test_temp_path;

const std::string kGridCup = std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml";

// A two-cell study of the full controller, each trial cut to `limit` simulated seconds.
std::string run_small_study(const std::string& limit) {
  const std::string dir = test_temp_path("_study");
  std::filesystem::remove_all(dir);
  const CliResult grid = run_cli("grid --scenario " + kGridCup +
                                 " --set grid.step=0.05 --set 'grid.x_range=[-0.05,0.0]' --set "
                                 "'grid.y_range=[0.0,0.0]' --set task.time_limit=" +
                                 limit + " --controllers full --quiet --out " + dir);
  EXPECT_EQ(grid.code, 0) << grid.err;
  return dir;
}

// Distinct colours of an RGB PNG (0 when it cannot be read).
std::size_t distinct_colours(const std::string& path, int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return 0;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return 0;
  width = static_cast<int>(image.width);
  height = static_cast<int>(image.height);
  std::set<int> colours;
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3) {
    colours.insert(pixels[i] << 16 | pixels[i + 1] << 8 | pixels[i + 2]);
  }
  return colours.size();
}

TEST(Viewer, NoDisplayIsOneLineAndExitCode2) {
  const CliResult none = rg::testing::run_cli_env("env -u DISPLAY", "view --scenario " + kGridCup);
  EXPECT_EQ(none.code, 2) << none.err;
  EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;
  EXPECT_NE(none.err.find("DISPLAY"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("xvfb-run"), std::string::npos) << none.err;
}

TEST(Viewer, UnderXvfbShowsTheTrialAndEndsWithTheStudysRow) {
  rg::testing::Xvfb x(test_temp_path("_x"));
  if (!x.available()) GTEST_SKIP() << "viewer not tested: " << x.why_not();
  const std::string dir = run_small_study("0.8");
  const std::string png = test_temp_path(".png");
  std::filesystem::remove(png);
  const CliResult r = rg::testing::run_cli_env(
      "DISPLAY=" + x.display(), "view --from " + dir +
                                    " --cell -1,0 --controller full --unpaced --fps 20 --width "
                                    "480 --height 270 --layout scene+hand --screenshot-after 400 "
                                    "--screenshot " +
                                    png + " --exit-at-end");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("matches trials.csv"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("viewer: "), std::string::npos) << r.out;
  int w = 0, h = 0;
  // the scene, the hand close-up, the chart and the text: hundreds of colours, not a cleared
  // window's one
  EXPECT_GT(distinct_colours(png, w, h), 200u) << png;
  EXPECT_EQ(w, 480);
  EXPECT_EQ(h, 270);
}

TEST(Viewer, ScenarioCellIsTheTrialGridRuns) {
  rg::testing::Xvfb x(test_temp_path("_x"));
  if (!x.available()) GTEST_SKIP() << "viewer not tested: " << x.why_not();
  const std::string dir = run_small_study("0.3");
  const CliResult r = rg::testing::run_cli_env(
      "DISPLAY=" + x.display(),
      "view --scenario " + dir +
          "/scenario.yaml --cell 0,0 --controller full --unpaced --fps 10 --width 160 "
          "--height 120 --exit-at-end");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::size_t at = r.out.find("\nfull,");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string row = r.out.substr(at + 1, r.out.find('\n', at + 1) - at);
  const std::string csv = rg::testing::slurp(dir + "/trials.csv");
  EXPECT_NE(csv.find("\n" + row), std::string::npos) << row << "\nnot in\n" << csv;
}

TEST(Viewer, BadLayoutAndScreenshotOptionsAreOneLine) {
  for (const std::string args :
       {"--layout sideways", "--screenshot-after 10", "--cell 0,0", "--speed 0"}) {
    const CliResult r =
        rg::testing::run_cli_env("DISPLAY=:9999", "view --scenario " + kGridCup + " " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  }
}

TEST(Video, SceneHandLayoutHasTheSizeAsked) {
  const std::string mp4 = test_temp_path(".mp4");
  std::filesystem::remove(mp4);  // an existing output is refused without --force
  const CliResult r = run_cli("render --scenario " + std::string(RG_SOURCE_DIR) +
                              "/scenarios/table_cup.yaml --set task.time_limit=0.2 --width 320 "
                              "--height 180 --fps 10 --layout scene+hand --out " +
                              mp4);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("320x180"), std::string::npos) << r.out;
  EXPECT_GT(std::filesystem::file_size(mp4), 1000u);
}

TEST(Video, GridVideosRendersTheChosenCellsFromTheStudy) {
  const std::string dir = test_temp_path("_study");
  std::filesystem::remove_all(dir);
  const CliResult r = run_cli("grid --scenario " + kGridCup +
                              " --set grid.step=0.05 --set 'grid.x_range=[-0.05,0.0]' --set "
                              "'grid.y_range=[0.0,0.0]' --set task.time_limit=0.3 --controllers "
                              "full --quiet --videos 1 --out " +
                              dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // with a 0.3 s limit every trial times out: the failure nearest the nominal cell is (0, 0)
  EXPECT_TRUE(std::filesystem::exists(dir + "/videos/full_ix0_iy0.mp4")) << r.out;
  EXPECT_NE(r.out.find("the row of trials.csv"), std::string::npos) << r.out;
}

TEST(Video, GridVideosWithoutGlFailsBeforeTheStudy) {
  const std::string dir = test_temp_path("_study");
  std::filesystem::remove_all(dir);
  const CliResult r = rg::testing::run_cli_env(
      "MUJOCO_GL=nonsense", "grid --scenario " + kGridCup +
                                " --set grid.step=0.05 --set 'grid.x_range=[0.0,0.0]' --set "
                                "'grid.y_range=[0.0,0.0]' --controllers full --quiet --videos 1 "
                                "--out " +
                                dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/trials.csv"));
}

TEST(VideoCells, FailuresNearestTheNominalCellFirstThenTheOutermostSuccesses) {
  auto row = [](const char* c, int ix, double dx, TrialOutcome o) {
    TrialRecord r;
    r.controller = c;
    r.ix = ix;
    r.dx_mm = dx;
    r.outcome = o;
    return r;
  };
  const std::vector<TrialRecord> rows = {
      row("full", 0, 0, TrialOutcome::kSuccess), row("full", -4, -50, TrialOutcome::kMissed),
      row("full", 2, 25, TrialOutcome::kDropped), row("full", 1, 12.5, TrialOutcome::kSuccess),
      row("baseline", 2, 25, TrialOutcome::kMissed)};
  const auto chosen = choose_video_cells(rows, 4);
  ASSERT_EQ(chosen.size(), 4u);
  EXPECT_EQ(video_file_name(chosen[0]), "full_ix2_iy0.mp4");  // ties keep trials.csv's order
  EXPECT_EQ(video_file_name(chosen[1]), "baseline_ix2_iy0.mp4");
  EXPECT_EQ(video_file_name(chosen[2]), "full_ix-4_iy0.mp4");
  EXPECT_EQ(video_file_name(chosen[3]), "full_ix1_iy0.mp4");  // then the outermost success
  EXPECT_EQ(choose_video_cells(rows, 0).size(), 0u);
}

}  // namespace
}  // namespace rg
