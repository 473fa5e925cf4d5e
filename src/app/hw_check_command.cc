// reflexgrasp hw-check: ping every CAN device and compare it with the configuration (hw/README.md
// "Before a run"). Exit 0 when all agree, 2 (one line on stderr) when they do not.

#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "hw/hw_check.h"
#include "hw/transport_factory.h"
#include "scenario/scenario_loader.h"
#include "wire/can_config.h"

namespace rg::app {
namespace {

struct HwCheckArgs {
  ScenarioArgs scenario;
  std::string backend = "can";
  std::string transport, iface, board_transport, board_iface;
};

int run_hw_check(const HwCheckArgs& args) {
  if (args.backend != "can") {
    throw ConfigError("--backend: hw-check needs the CAN backend; fix: --backend=can");
  }
  const Scenario s = load_scenario(args.scenario.scenario, args.scenario.overrides);
  const hw::CanConfig config =
      hw::default_can_config(s.hw, s.rates.controller_hz, s.sensors.contact_force_floor);
  hw::check_can_config(config);
  hw::OpenBuses buses =
      hw::open_buses({args.transport, args.iface, args.board_transport, args.board_iface},
                     hw::BusSide::kController);
  hw::Transport& board_bus = buses.board ? *buses.board : *buses.arm;
  const hw::HwCheckResult r =
      hw::hw_check(hw::BusPair{buses.arm.get(), &board_bus}, config, [](const std::string& line) {
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
      });
  std::printf("%s", r.report.c_str());
  std::fflush(stdout);
  if (!r.mismatch.empty()) throw ConfigError("hw-check: " + r.mismatch);
  std::printf("hw-check: every device agrees with the configuration\n");
  return 0;
}

}  // namespace

void add_hw_check_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<HwCheckArgs>();
  auto* cmd = app.add_subcommand(
      "hw-check",
      "ping every CAN device, print its layout and ranges as configured, refuse a "
      "mismatch");
  add_scenario_options(cmd, args->scenario, true);
  cmd->add_option("--backend", args->backend, "can (the only one with devices to check)");
  add_bus_options(cmd, {&args->transport, &args->iface, &args->board_transport, &args->board_iface},
                  BusSide::kController);
  cmd->callback([args, &exit_code] { exit_code = run_hw_check(*args); });
}

}  // namespace rg::app
