#pragma once
// The CLI's subcommands (DESIGN.md §9). Each returns the process exit code; ConfigError escapes
// to main(), which prints it as one line and exits with 2.

#include <string>
#include <vector>

namespace rg::app {

struct ScenarioArgs {
  std::string scenario;
  std::vector<std::string> overrides;  // --set k=v
};

int run_info(const std::string& model_path, const ScenarioArgs& args);
int run_keys();
int run_single(const ScenarioArgs& args, const std::string& backend);

}  // namespace rg::app
