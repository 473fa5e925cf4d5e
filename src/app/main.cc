// reflexgrasp: the command-line front end. Thin: parse, call, report.

#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "core/error.h"

namespace rg::app {

void add_scenario_options(CLI::App* cmd, ScenarioArgs& args, bool required) {
  auto* opt = cmd->add_option("--scenario", args.scenario, "scenario YAML (see scenarios/)");
  if (required) opt->required();
  cmd->add_option("--set", args.overrides,
                  "override a scenario key, e.g. --set rates.controller_hz=1000 (repeatable)")
      ->take_all();
}

}  // namespace rg::app

int main(int argc, char** argv) {
  CLI::App app{"reflexgrasp: reflexive grasping simulation and evaluation harness"};
  app.require_subcommand(1);
  int exit_code = 0;
  rg::app::add_info_command(app, exit_code);
  rg::app::add_keys_command(app, exit_code);
  rg::app::add_run_command(app, exit_code);
  rg::app::add_grid_command(app, exit_code);
  rg::app::add_clutter_command(app, exit_code);
  rg::app::add_merge_command(app, exit_code);
  rg::app::add_emulate_command(app, exit_code);
  rg::app::add_render_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const rg::ConfigError& e) {
    std::fprintf(stderr, "reflexgrasp: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reflexgrasp: internal error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
