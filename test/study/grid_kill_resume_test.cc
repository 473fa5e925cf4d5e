// A real `reflexgrasp grid` process killed with SIGKILL mid-run and resumed gives the very
// trials.csv and summary.json of an uninterrupted run: no trial lost, none repeated, no torn line.
// (grid_study_test.cc simulates the kill by truncating the file; this one kills the process.)

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "support/cli_runner.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

extern char** environ;

namespace rg {
namespace {

namespace fs = std::filesystem;
using rg::testing::fresh_dir;
using rg::testing::run_cli;
using rg::testing::slurp;
using rg::testing::test_temp_path;

// 3 x 3 cells x 3 controllers = 27 trials, the CI grid's step on a smaller range
const std::vector<std::string> kStudy = {"grid",
                                         "--scenario",
                                         std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml",
                                         "--set",
                                         "grid.step=0.025",
                                         "--set",
                                         "grid.x_range=[-0.025,0.025]",
                                         "--set",
                                         "grid.y_range=[-0.025,0.025]",
                                         "--jobs",
                                         "2"};
constexpr int kTrials = 27;

std::string study_args(const fs::path& out) {
  std::string args;
  for (const auto& a : kStudy) args += "'" + a + "' ";
  return args + "--out " + out.string();
}

long complete_rows(const fs::path& csv) {
  const std::string text = slurp(csv.string());
  const long lines = static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  return std::max(0L, lines - 1);  // the header
}

TEST(GridKillResume, AStudyKilledMidRunResumesToTheUninterruptedResult) {
  const fs::path whole = fresh_dir("whole"), killed = fresh_dir("killed");
  const testing::CliResult w = run_cli(study_args(whole) + " --quiet");
  ASSERT_EQ(w.code, 0) << w.err;
  ASSERT_EQ(complete_rows(whole / "trials.csv"), kTrials);

  // start the same study and SIGKILL it once a few rows are on disk
  std::vector<std::string> args = {RG_CLI_PATH};
  args.insert(args.end(), kStudy.begin(), kStudy.end());
  for (const char* a : {"--quiet", "--out"}) args.emplace_back(a);
  args.push_back(killed.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&io, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &io, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&io);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  long rows_at_kill = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    rows_at_kill = complete_rows(killed / "trials.csv");
    if (rows_at_kill >= 6) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  // it died of the kill, mid-run: no summary yet, trials missing
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  ASSERT_FALSE(fs::exists(killed / "summary.json"));
  const long rows_left = complete_rows(killed / "trials.csv");
  ASSERT_GE(rows_left, rows_at_kill);
  ASSERT_LT(rows_left, kTrials) << "the study finished before the kill; make it larger";

  const testing::CliResult r = run_cli(study_args(killed) + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  // the resume ran only what was missing
  // (built with +=: GCC 12 warns falsely, -Wrestrict, on "(" + std::string)
  std::string resumed = "(";
  resumed += std::to_string(rows_left);
  resumed += " resumed)";
  EXPECT_NE(r.out.find(resumed), std::string::npos) << r.out;
  EXPECT_EQ(slurp((whole / "trials.csv").string()), slurp((killed / "trials.csv").string()));
  EXPECT_EQ(slurp((whole / "summary.json").string()), slurp((killed / "summary.json").string()));
}

}  // namespace
}  // namespace rg
