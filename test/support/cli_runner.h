#pragma once
// Runs the reflexgrasp CLI (RG_CLI_PATH) from a test and captures its exit code and output.
// Each test gets its own capture files: ctest runs tests in parallel processes.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace rg::testing {

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A path in the test temp dir unique to the running test.
inline std::string test_temp_path(const std::string& suffix) {
  return ::testing::TempDir() + "/" +
         ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + suffix;
}

inline CliResult run_cli(const std::string& args) {
  const std::string out = test_temp_path(".out"), err = test_temp_path(".err");
  const std::string cmd = std::string(RG_CLI_PATH) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// The CLI with `env` before it: "DISPLAY=:3", "env -u DISPLAY".
inline CliResult run_cli_env(const std::string& env, const std::string& args) {
  const std::string out = test_temp_path(".out"), err = test_temp_path(".err");
  const std::string cmd = env + " " + RG_CLI_PATH + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace rg::testing
