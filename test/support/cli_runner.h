#pragma once
// Runs the reflexgrasp CLI (RG_CLI_PATH) from a test and captures its exit code and output.
// Each test gets its own capture files (support/temp_dir.h): ctest runs tests in parallel
// processes.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "support/file_text.h"
#include "support/temp_dir.h"

namespace rg::testing {

struct CliResult {
  int code = -1;
  std::string out, err;
};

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
