// `reflexgrasp emulate`: the robot's CAN side (seven MIT drives, the gripper board) played by the
// MuJoCo simulation, for `reflexgrasp run --backend=can` hardware-in-the-loop style.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "hw/emulator.h"
#include "hw/stop_signal.h"
#include "hw/transport_factory.h"
#include "scenario/scenario_loader.h"
#include "wire/can_config.h"

namespace rg::app {
namespace {

struct EmulateArgs {
  ScenarioArgs scenario;
  std::string transport, iface, board_transport, board_iface;
  double duration = 0.0;
  hw::EmulatorFaults faults;
  std::string wrong_id;  // "J:ID"
  std::string fault_seed = "1";
};

// Checks the --fault options and parses --wrong-id J:ID (drive jJ's replies name CAN id ID).
void check_faults(EmulateArgs& a) {
  auto fraction = [](double v, const char* option) {
    if (!(v >= 0.0 && v <= 1.0)) {
      throw ConfigError(std::string(option) + ": must be a fraction in [0, 1]");
    }
  };
  fraction(a.faults.drop_replies, "--drop-replies");
  fraction(a.faults.corrupt_replies, "--corrupt-replies");
  if (!(a.faults.after >= 0.0)) throw ConfigError("--faults-after: must be >= 0 s");
  if (!(a.faults.board_silent_after >= 0.0)) {
    throw ConfigError("--board-silent-after: must be >= 0 s");
  }
  if (!(a.duration >= 0.0) || !std::isfinite(a.duration)) {
    throw ConfigError("--duration: must be a finite number of seconds >= 0 (0: until Ctrl-C)");
  }
  {
    // from_chars, not CLI11's integer: -1 and 2^64 and more must not wrap to a seed
    const std::string& t = a.fault_seed;
    std::uint64_t seed = 0;
    const auto rs = std::from_chars(t.data(), t.data() + t.size(), seed);
    if (t.empty() || rs.ec != std::errc() || rs.ptr != t.data() + t.size()) {
      throw ConfigError("--fault-seed: expected a whole number from 0 below 2^64, got '" +
                        printable(t) + "' (e.g. --fault-seed 7)");
    }
    a.faults.seed = seed;
  }
  if (a.wrong_id.empty()) return;
  // from_chars, not sscanf's %u: 4294967297 must not wrap to 1
  unsigned j = 0, id = 0;
  const std::string& w = a.wrong_id;
  const auto colon = w.find(':');
  const char* end = w.data() + w.size();
  bool ok = colon != std::string::npos && colon > 0 && colon + 1 < w.size();
  if (ok) {
    const auto rj = std::from_chars(w.data(), w.data() + colon, j);
    const auto ri = std::from_chars(w.data() + colon + 1, end, id);
    ok =
        rj.ec == std::errc() && rj.ptr == w.data() + colon && ri.ec == std::errc() && ri.ptr == end;
  }
  if (!ok || j < 1 || j > static_cast<unsigned>(kArmJoints) || id > 255) {
    throw ConfigError(
        "--wrong-id: expected J:ID with J the drive 1..7 and ID a CAN id 0..255, got '" +
        printable(a.wrong_id) + "' (e.g. --wrong-id 3:5)");
  }
  a.faults.wrong_id_drive = static_cast<int>(j) - 1;
  a.faults.wrong_id = id;
}

int run_emulate(const EmulateArgs& args) {
  const Scenario s = load_scenario(args.scenario.scenario, args.scenario.overrides);
  const hw::CanConfig config =
      hw::default_can_config(s.hw, s.rates.controller_hz, s.sensors.contact_force_floor);
  EmulateArgs checked = args;
  check_faults(checked);
  hw::OpenBuses buses = hw::open_buses(
      {args.transport, args.iface, args.board_transport, args.board_iface}, hw::BusSide::kRobot);
  hw::Transport& board_bus = buses.board ? *buses.board : *buses.arm;
  hw::Emulator emulator(s, config, *buses.arm, board_bus, checked.faults);
  std::printf(
      "emulating drives j1..j7 (CAN ids %u..%u, replies on %u) on %s and the gripper board "
      "(commands on %u, %u, state on %u, %u) on %s, booting as eb563df: silent until its mode "
      "frame, then %.1f s of start-up (hw.board_startup); Ctrl-C to stop\n",
      static_cast<unsigned>(config.motors.front().id),
      static_cast<unsigned>(config.motors.back().id), static_cast<unsigned>(config.master_id),
      buses.arm->name().c_str(), static_cast<unsigned>(config.gripper.ids.left_command),
      static_cast<unsigned>(config.gripper.ids.right_command),
      static_cast<unsigned>(config.gripper.ids.joint_state),
      static_cast<unsigned>(config.gripper.ids.sensors), board_bus.name().c_str(),
      config.gripper.startup);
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
  add_bus_options(cmd, {&args->transport, &args->iface, &args->board_transport, &args->board_iface},
                  BusSide::kRobot);
  cmd->add_option("--duration", args->duration,
                  "stop after this many seconds (default: until Ctrl-C)")
      ->check(CLI::Range(0.0, 1e7));
  cmd->add_option("--drop-replies", args->faults.drop_replies,
                  "fault: fraction of replies (every device) never sent")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--corrupt-replies", args->faults.corrupt_replies,
                  "fault: fraction of replies sent corrupted (the receiver's CRC check fails)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--wrong-id", args->wrong_id,
                  "fault: J:ID, drive jJ's replies name CAN id ID (e.g. 3:5)");
  cmd->add_option("--board-silent-after", args->faults.board_silent_after,
                  "fault: the gripper board stops answering after this many simulated seconds")
      ->check(CLI::Range(0.0, 1e7));
  cmd->add_option("--faults-after", args->faults.after,
                  "the faults above start after this many simulated seconds (default 0)")
      ->check(CLI::Range(0.0, 1e7));
  cmd->add_option("--fault-seed", args->fault_seed, "seed of the fault draws (default 1)");
  cmd->callback([args, &exit_code] { exit_code = run_emulate(*args); });
}

}  // namespace rg::app
