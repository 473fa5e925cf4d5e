// One writer per results directory (issue 31, cause C): a second run on a study's --out is refused
// at once in one line naming the first, two runs started together leave one study whose rows
// resume, and a killed run leaves no lock behind.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <thread>

#include "support/cli_runner.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using rg::testing::CliResult;
using rg::testing::line_count;
using rg::testing::run_cli;
using rg::testing::slurp;

const std::string kRunsScenario = std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml";
// six cells of the full controller: long enough for a second run to start while it runs
const std::string kSix =
    " --set grid.step=0.05 --set 'grid.x_range=[-0.1,0.0]' --set 'grid.y_range=[0.0,0.05]' "
    "--controllers full --quiet --out ";

// The CLI as a child process, its output to files; wait() returns its exit code.
struct Background {
  pid_t pid = -1;
  std::string err;
  Background(const std::string& args, const std::string& name) {
    err = rg::testing::test_temp_path("_" + name + ".err");
    pid = ::fork();
    if (pid == 0) {
      const std::string cmd =
          "exec " + std::string(RG_CLI_PATH) + " " + args + " >/dev/null 2>" + err;
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  int wait() {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
};

// Waits (up to a minute: a loaded machine) until `path` exists.
bool wait_for(const fs::path& path) {
  for (int i = 0; i < 6000; ++i) {
    if (fs::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// The (controller, cell) of each row; false when one appears twice.
bool rows_unique(const fs::path& csv, std::size_t* rows) {
  const std::string text = slurp(csv);
  std::set<std::string> keys;
  std::size_t n = 0;
  std::size_t pos = text.find('\n') + 1;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string line = text.substr(pos, nl - pos);
    const std::size_t second = line.find(',', line.find(',') + 1);
    if (!keys.insert(line.substr(0, second)).second) return false;
    ++n;
    pos = nl + 1;
  }
  *rows = n;
  return true;
}

TEST(ConcurrentRuns, ASecondRunIsRefusedAtOnceNamingTheFirst) {
  const fs::path out = rg::testing::fresh_dir("study");
  Background first("grid --scenario " + kRunsScenario + kSix + out.string(), "first");
  // scenario.yaml is written under the lock, at the first trial's row
  ASSERT_TRUE(wait_for(out / "scenario.yaml"));
  const auto t0 = std::chrono::steady_clock::now();
  const CliResult second = run_cli("grid --scenario " + kRunsScenario + kSix + out.string());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(second.code, 2) << second.err;
  EXPECT_EQ(line_count(second.err), 1) << second.err;
  EXPECT_NE(second.err.find("process " + std::to_string(first.pid)), std::string::npos)
      << second.err;
  EXPECT_NE(second.err.find("is writing to this directory"), std::string::npos) << second.err;
  // refused before it built a model or ran a trial (a trial takes seconds)
  EXPECT_LT(took, 30.0);
  EXPECT_EQ(first.wait(), 0) << slurp(first.err);
  std::size_t rows = 0;
  EXPECT_TRUE(rows_unique(out / "trials.csv", &rows));
  EXPECT_EQ(rows, 6u);
}

TEST(ConcurrentRuns, TwoRunsStartedTogetherLeaveOneStudyThatResumes) {
  const fs::path out = rg::testing::fresh_dir("study");
  Background a("grid --scenario " + kRunsScenario + kSix + out.string(), "a");
  Background b("grid --scenario " + kRunsScenario + kSix + out.string(), "b");
  const int code_a = a.wait(), code_b = b.wait();
  // one wrote the study; the other was refused in one line, never aborted
  EXPECT_EQ(std::multiset<int>({code_a, code_b}), std::multiset<int>({0, 2}))
      << slurp(a.err) << slurp(b.err);
  const std::string refused = code_a == 2 ? slurp(a.err) : slurp(b.err);
  EXPECT_EQ(line_count(refused), 1) << refused;
  EXPECT_EQ(refused.find("terminate"), std::string::npos) << refused;
  std::size_t rows = 0;
  EXPECT_TRUE(rows_unique(out / "trials.csv", &rows));
  EXPECT_EQ(rows, 6u);
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  const CliResult again = run_cli("grid --scenario " + kRunsScenario + kSix + out.string());
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("no trial run now (6 resumed"), std::string::npos) << again.out;
}

TEST(ConcurrentRuns, AKilledRunLeavesNoLockBehind) {
  const fs::path out = rg::testing::fresh_dir("study");
  Background first("grid --scenario " + kRunsScenario + kSix + out.string(), "first");
  ASSERT_TRUE(wait_for(out / "scenario.yaml"));
  ::kill(first.pid, SIGKILL);
  EXPECT_EQ(first.wait(), 128 + SIGKILL);
  const CliResult resumed = run_cli("grid --scenario " + kRunsScenario + kSix + out.string());
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  std::size_t rows = 0;
  EXPECT_TRUE(rows_unique(out / "trials.csv", &rows));
  EXPECT_EQ(rows, 6u);
}

}  // namespace
