#pragma once
// The CLI's subcommands (docs/cli.md "The command line"). Each add_*_command registers one
// subcommand on the app; its callback stores the process exit code in `exit_code`. A ConfigError
// escapes to main(), which prints it as one line and exits with 2.

#include <CLI/CLI.hpp>
#include <array>
#include <string>
#include <vector>

namespace rg::app {

struct ScenarioArgs {
  std::string scenario;
  std::vector<std::string> overrides;  // --set k=v
};

// --scenario FILE and --set k=v..., shared by every subcommand that runs a scenario.
void add_scenario_options(CLI::App* cmd, ScenarioArgs& args, bool required);

// What the sweeps of grid studies (bandwidth, prob, tune) share with `grid`.
struct SweepArgs {
  std::string controllers;  // comma-separated; empty: the scenario's grid.controllers
  int jobs = 1;
  std::string out;
  bool quiet = false;
  double step = 0.025;  // [m] the coarse grid
};
void add_sweep_options(CLI::App* cmd, SweepArgs& args, const std::string& default_controllers);
// The files a scenario run reads that an output must never replace: the scenario file and the
// model's scene file (resolved as the model builder does; "" when it does not resolve).
std::vector<std::string> scenario_inputs(const std::string& scenario_path,
                                         const std::string& model_scene);
// --transport, --iface, --board-transport, --board-iface: the drives' bus and the gripper board's
// own (empty: the drives'), for the side that listens (`emulate`, the robot) or the side that
// connects (`hw-check`, `run --backend=can`); `prefix` starts each help line (run's
// "--backend=can: "). The four options, in that order.
enum class BusSide { kRobot, kController };
struct BusFields {
  std::string* transport;
  std::string* iface;
  std::string* board_transport;
  std::string* board_iface;
};
std::array<CLI::Option*, 4> add_bus_options(CLI::App* cmd, const BusFields& fields, BusSide side,
                                            const std::string& prefix = "");
// "a, b,c" -> {a, b, c} (scenario/list_value.h); a bad entry is a ConfigError naming `flag`
std::vector<std::string> split_list(const std::string& text, const std::string& flag);

// Every subcommand's options: no empty value, every number finite and declaring its range
// (option_rules.cc). Called once all commands are added.
void apply_option_rules(CLI::App& app);

void add_info_command(CLI::App& app, int& exit_code);
void add_keys_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_grid_command(CLI::App& app, int& exit_code);
void add_merge_command(CLI::App& app, int& exit_code);
void add_emulate_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_bandwidth_command(CLI::App& app, int& exit_code);
void add_prob_command(CLI::App& app, int& exit_code);
void add_tune_command(CLI::App& app, int& exit_code);
void add_clutter_command(CLI::App& app, int& exit_code);
void add_view_command(CLI::App& app, int& exit_code);
void add_hw_check_command(CLI::App& app, int& exit_code);

}  // namespace rg::app
