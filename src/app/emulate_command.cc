// `reflexgrasp emulate`: the robot's CAN side (seven MIT drives, the gripper board) played by the
// MuJoCo simulation, for `reflexgrasp run --backend=can` hardware-in-the-loop style.

#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "hw/can_config.h"
#include "hw/emulator.h"
#include "hw/stop_signal.h"
#include "hw/transport_factory.h"
#include "scenario/scenario_loader.h"

namespace rg::app {
namespace {

struct EmulateArgs {
  ScenarioArgs scenario;
  std::string transport, iface;
  double duration = 0.0;
};

int run_emulate(const EmulateArgs& args) {
  const Scenario s = load_scenario(args.scenario.scenario, args.scenario.overrides);
  const hw::CanConfig config = hw::default_can_config(s);
  auto transport = hw::open_transport(args.transport, args.iface, hw::BusSide::kRobot);
  hw::Emulator emulator(s, config, *transport);
  std::printf(
      "emulating drives j1..j7 (CAN ids %u..%u, replies on %u) and the gripper board (0x%X -> "
      "0x%X) on %s; Ctrl-C to stop\n",
      static_cast<unsigned>(config.motors.front().id),
      static_cast<unsigned>(config.motors.back().id), static_cast<unsigned>(config.master_id),
      static_cast<unsigned>(config.gripper.command_id),
      static_cast<unsigned>(config.gripper.state_id), transport->name().c_str());
  std::fflush(stdout);
  hw::StopSignal::install();
  const double duration = args.duration > 0 ? args.duration : hw::kServeForever;
  const Status status = emulator.serve([] { return hw::StopSignal::requested(); }, duration);
  hw::StopSignal::uninstall();
  std::printf("%s\n", emulator.summary().c_str());
  return status == Status::kOk ? 0 : 1;
}

}  // namespace

void add_emulate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<EmulateArgs>();
  auto* cmd = app.add_subcommand(
      "emulate", "play the robot's CAN side (MIT drives, gripper board) from the simulation");
  add_scenario_options(cmd, args->scenario, true);
  cmd->add_option("--transport", args->transport, "udp:HOST:PORT to listen on (or can:IFACE)");
  cmd->add_option("--iface", args->iface, "SocketCAN interface, e.g. vcan0");
  cmd->add_option("--duration", args->duration,
                  "stop after this many seconds (default: until Ctrl-C)");
  cmd->callback([args, &exit_code] { exit_code = run_emulate(*args); });
}

}  // namespace rg::app
