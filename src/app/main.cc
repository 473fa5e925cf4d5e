// reflexgrasp: the command-line front end. Thin: parse, call, report.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "core/error.h"

namespace {

void add_scenario_options(CLI::App* cmd, rg::app::ScenarioArgs& args, bool required) {
  auto* opt = cmd->add_option("--scenario", args.scenario, "scenario YAML (see scenarios/)");
  if (required) opt->required();
  cmd->add_option("--set", args.overrides,
                  "override a scenario key, e.g. --set rates.controller_hz=1000")
      ->take_all();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"reflexgrasp: reflexive grasping simulation and evaluation harness"};
  app.require_subcommand(1);

  rg::app::ScenarioArgs info_args;
  std::string model_path;
  auto* info =
      app.add_subcommand("info", "joints, actuators, cables, sensors and rates of a model");
  info->add_option("--model", model_path, "MJCF file (default: the scenario's scene)");
  add_scenario_options(info, info_args, false);

  auto* keys = app.add_subcommand("keys", "every scenario key with its meaning, unit and range");

  rg::app::ScenarioArgs run_args;
  std::string backend = "sim";
  auto* run = app.add_subcommand("run", "one simulated run of a scenario, printed as it goes");
  add_scenario_options(run, run_args, true);
  run->add_option("--backend", backend, "sim | can")->check(CLI::IsMember({"sim", "can"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*info) return rg::app::run_info(model_path, info_args);
    if (*keys) return rg::app::run_keys();
    if (*run) return rg::app::run_single(run_args, backend);
  } catch (const rg::ConfigError& e) {
    std::fprintf(stderr, "reflexgrasp: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reflexgrasp: internal error: %s\n", e.what());
    return 1;
  }
  return 1;
}
