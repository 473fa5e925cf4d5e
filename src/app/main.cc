// reflexgrasp: the command-line front end. Thin: parse, call, report.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <new>
#include <regex>
#include <sstream>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "scenario/list_value.h"
#include "sim/model_files.h"

namespace rg::app {

void add_scenario_options(CLI::App* cmd, ScenarioArgs& args, bool required) {
  auto* opt = cmd->add_option("--scenario", args.scenario, "scenario YAML (see scenarios/)");
  if (required) opt->required();
  cmd->add_option("--set", args.overrides,
                  "override a scenario key, e.g. --set rates.controller_hz=1000 (repeatable)")
      ->take_all();
}

void add_sweep_options(CLI::App* cmd, SweepArgs& args, const std::string& default_controllers) {
  cmd->add_option(
      "--controllers", args.controllers,
      "comma-separated, e.g. baseline,partial,full (default: " + default_controllers + ")");
  cmd->add_option("--jobs", args.jobs, "parallel trials (one MuJoCo data each)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--out", args.out, "output directory (one grid study per variant inside)")
      ->required();
  cmd->add_option("--step", args.step,
                  "grid cell size [m] (replaces grid.step; 0.0125: the paper's)")
      ->check(CLI::Range(0.001, 0.2));
  cmd->add_flag("--quiet", args.quiet, "no progress line");
}

std::vector<std::string> scenario_inputs(const std::string& scenario_path,
                                         const std::string& model_scene) {
  std::vector<std::string> inputs = {scenario_path};
  try {
    inputs.push_back(resolve_model_path(model_scene, "model.scene"));
  } catch (const ConfigError&) {
    // the model's own check reports it, where the model is built
  }
  return inputs;
}

std::vector<std::string> split_list(const std::string& text, const std::string& flag) {
  try {
    return parse_list(text);
  } catch (const ConfigError& e) {
    throw ConfigError(flag + ": " + e.what());
  }
}

}  // namespace rg::app

namespace {

// an error message as the one line the CLI promises, whatever text it quotes
std::string one_line(const std::string& what) { return rg::printable(what, 1000); }

// CLI11 prints a range's bounds with std::to_string ("1.000000 to 240.000000", a double's
// maximum in 309 digits): every such number as short_number prints it
std::string short_numbers(const std::string& text) {
  static const std::regex fixed("-?[0-9]+\\.[0-9]{6}");
  std::string out;
  auto last = text.cbegin();
  for (std::sregex_iterator it(text.begin(), text.end(), fixed), end; it != end; ++it) {
    out.append(last, text.cbegin() + it->position());
    out += rg::short_number(std::strtod(it->str().c_str(), nullptr));
    last = text.cbegin() + it->position() + it->length();
  }
  out.append(last, text.cend());
  return out;
}

void add_commands(CLI::App& app, int& exit_code) {
  rg::app::add_info_command(app, exit_code);
  rg::app::add_keys_command(app, exit_code);
  rg::app::add_run_command(app, exit_code);
  rg::app::add_grid_command(app, exit_code);
  rg::app::add_clutter_command(app, exit_code);
  rg::app::add_merge_command(app, exit_code);
  rg::app::add_emulate_command(app, exit_code);
  rg::app::add_hw_check_command(app, exit_code);
  rg::app::add_render_command(app, exit_code);
  rg::app::add_view_command(app, exit_code);
  rg::app::add_bandwidth_command(app, exit_code);
  rg::app::add_prob_command(app, exit_code);
  rg::app::add_tune_command(app, exit_code);
  rg::app::apply_option_rules(app);
}

// CLI11 reads an unknown first word as "A subcommand is required": name it instead
bool refuse_unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc <= 1 || argv[1][0] == '-') return false;
  std::string names;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    known = known || sub->get_name() == argv[1];
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  if (known) return false;
  std::fprintf(stderr, "reflexgrasp: error: unknown command '%s'; fix: one of %s\n",
               rg::printable(argv[1]).c_str(), names.c_str());
  return true;
}

// one line, as for every bad input (CLI11's own report adds a second)
int report_parse_error(const CLI::ParseError& e, int argc, char** argv) {
  std::string what = short_numbers(e.what());
  // a range check reached before the empty-value rule: say what was wrong first
  const std::string empty = "Value  not in range";
  if (const auto at = what.find(empty); at != std::string::npos) {
    what.replace(at, empty.size(),
                 "an empty value (give a value, or leave the option out), not in range");
  }
  for (char& c : what) c = c == '\n' ? ' ' : c;
  std::fprintf(stderr, "reflexgrasp: error: %s; fix: see reflexgrasp %s --help\n",
               rg::printable(what, 300).c_str(), argc > 1 && argv[1][0] != '-' ? argv[1] : "");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"reflexgrasp: reflexive grasping simulation and evaluation harness"};
  app.require_subcommand(1);
  int exit_code = 0;
  add_commands(app, exit_code);
  if (refuse_unknown_command(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return report_parse_error(e, argc, argv);
  } catch (const rg::ConfigError& e) {
    std::fprintf(stderr, "reflexgrasp: error: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const rg::IoError& e) {
    // the user's file system, not a bug: one line, exit 1 (docs/design.md "Errors")
    std::fprintf(stderr, "reflexgrasp: error: %s\n", one_line(e.what()).c_str());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "reflexgrasp: error: %s; fix: check the paths and free space\n",
                 one_line(e.what()).c_str());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "reflexgrasp: error: out of memory; fix: a smaller study or --jobs\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reflexgrasp: internal error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
