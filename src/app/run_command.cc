#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "control/grasp_controller_config.h"
#include "core/error.h"
#include "core/output_path.h"
#include "hw/can_run.h"
#include "render/controller_overlay.h"
#include "render/video_recorder.h"
#include "results/results_dir.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "study/cell_replay.h"
#include "trial/grasp_run.h"

namespace rg::app {

namespace {

struct RunArgs {
  ScenarioArgs scenario;
  std::string backend = "sim";
  std::string video;
  hw::CanRunOptions can;
  std::string from, cell, controller;  // --from DIR --cell IX,IY --controller NAME
  bool force = false;
  bool records_given = false;
};

// --video and --records before the robot or the simulation runs: never an input, never a
// study's file; the default records file (not named by the user) is replaced as a log is.
void check_run_outputs(const RunArgs& args, const std::vector<std::string>& inputs) {
  if (!args.video.empty()) check_single_output(args.video, "--video", inputs, args.force);
  if (args.backend == "can" && !args.can.records.empty()) {
    check_single_output(args.can.records, "--records", inputs, args.force || !args.records_given);
  }
}

// The narrated simulated trial, with --video: the render command's defaults (1280x720, 30 fps,
// free camera); the overlay shows the controller's phase and which potential fields act.
TrialResult simulate(const Scenario& s, const GraspRunSpec& spec, const std::string& video) {
  GraspStatus live;
  std::unique_ptr<VideoRecorder> recorder;
  if (!video.empty()) {
    VideoOptions options;
    options.out = video;
    options.tof_max_range = s.sensors.tof_max_range;
    recorder = std::make_unique<VideoRecorder>(options, overlay_from(live));
  }
  const TrialResult r = run_grasp(
      s, spec, stdout,
      [&](SimBackend& b) {
        if (recorder) recorder->attach(b);
      },
      &live);
  if (recorder) recorder->finish();
  std::printf("\n");
  print_grasp_outcome(stdout, r);
  return r;
}

int run_single(const RunArgs& args) {
  if (!args.cell.empty() || !args.controller.empty()) {
    throw ConfigError("--cell and --controller: only with --from DIR (a grid study to replay)");
  }
  if (args.scenario.scenario.empty()) {
    throw ConfigError("run: give --scenario FILE, or --from DIR --cell IX,IY --controller NAME");
  }
  const Scenario s = load_scenario(args.scenario.scenario, args.scenario.overrides);
  check_run_outputs(args, scenario_inputs(args.scenario.scenario, s.model.scene));
  // one plan for both backends: the simulated trial commands the same controller and goal
  if (args.backend == "can") return hw::run_on_can(s, reflex_run_plan(s), args.can, stdout);
  const TrialResult r =
      simulate(s, {controller_kind(s.controller.kind), s.object.offset, s.seed}, args.video);
  return r.record.outcome == TrialOutcome::kSimFault ? 1 : 0;
}

// --from: the study's trial again; 1 when its row differs from the study's (a bug: the physics
// is deterministic) or, as for `run`, when it is a simulation fault.
int replay_cell(const RunArgs& args) {
  if (!args.scenario.scenario.empty()) {
    throw ConfigError("--scenario: not with --from (DIR/scenario.yaml is the scenario replayed)");
  }
  if (!args.scenario.overrides.empty()) {
    throw ConfigError(
        "--set: not with --from (the study's scenario is replayed as it ran); to vary it, run "
        "--scenario DIR/scenario.yaml --set k=v");
  }
  if (args.backend != "sim") throw ConfigError("--backend: only sim with --from");
  if (args.cell.empty()) throw ConfigError("--from: needs --cell IX,IY (trials.csv's ix, iy)");
  if (args.controller.empty())
    throw ConfigError("--from: needs --controller baseline|partial|full");
  const CellReplay replay = prepare_cell_replay(args.from, args.cell, args.controller);
  check_run_outputs(args, scenario_inputs(replay.scenario_path, replay.scenario.model.scene));
  std::printf("replaying %s, cell %d (ix %d, iy %d), seed %llu\n", replay.scenario_path.c_str(),
              replay.cell.cell, replay.cell.ix, replay.cell.iy,
              static_cast<unsigned long long>(replay.spec.seed));
  const TrialResult r = simulate(replay.scenario, replay.spec, args.video);
  const std::string row = format_trial_row(replayed_record(replay, r));
  std::printf("\n%s\n%s\n", trial_csv_header().c_str(), row.c_str());
  const int fault_code = r.record.outcome == TrialOutcome::kSimFault ? 1 : 0;
  if (!replay.recorded) {
    std::printf("trials.csv has no row for %s, cell %d: nothing to compare\n",
                args.controller.c_str(), replay.cell.cell);
    return fault_code;
  }
  const std::string recorded = format_trial_row(*replay.recorded);
  if (recorded == row) {
    std::printf("matches trials.csv\n");
    return fault_code;
  }
  std::printf("DIFFERS from trials.csv (the physics is deterministic: a bug)\n");
  std::printf("trials.csv: %s\nreplayed:   %s\n", recorded.c_str(), row.c_str());
  const auto names = split_trial_row(trial_csv_header(), "header");
  const auto a = split_trial_row(recorded, "trials.csv"), b = split_trial_row(row, "replayed");
  for (std::size_t i = 0; i < names.size() && i < a.size() && i < b.size(); ++i) {
    if (a[i] != b[i]) {
      std::printf("  %s: %s -> %s\n", names[i].c_str(), a[i].c_str(), b[i].c_str());
    }
  }
  return 1;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "one run of a scenario, printed as it goes");
  add_scenario_options(cmd, args->scenario, false);
  cmd->add_option("--backend", args->backend, "sim | can")->check(CLI::IsMember({"sim", "can"}));
  cmd->add_option("--video", args->video, "also write an H.264 MP4 of the run (see `render`)");
  cmd->add_option("--from", args->from,
                  "replay one trial of the grid study in DIR (its scenario.yaml) exactly");
  cmd->add_option("--cell", args->cell, "--from: the cell, IX,IY as in trials.csv's ix, iy");
  cmd->add_option("--controller", args->controller, "--from: baseline | partial | full");
  const std::array<CLI::Option*, 4> bus = add_bus_options(
      cmd,
      {&args->can.transport, &args->can.iface, &args->can.board_transport, &args->can.board_iface},
      BusSide::kController, "--backend=can: ");
  auto* realtime =
      cmd->add_option("--realtime", args->can.realtime, "--backend=can: mlockall + SCHED_FIFO")
          ->check(CLI::IsMember({"enforce", "ignore"}));
  auto* watchdog =
      cmd->add_option("--watchdog-ms", args->can.watchdog_ms, "--backend=can: reply timeout [ms]")
          ->check(CLI::Range(0.1, 10000.0));
  auto* records = cmd->add_option(
      "--records", args->can.records,
      "--backend=can: CSV of the loop's last ticks, written when a fault stops the robot");
  cmd->add_flag("--force", args->force,
                "replace an existing --video or --records file (never a study's)");
  cmd->footer(
      "Either --scenario FILE [--set k=v]...: the trial of controller.kind with the object at\n"
      "task.target_xy + object.offset, seeded with the scenario's seed.\n"
      "Or --from DIR --cell IX,IY --controller NAME [--video X.mp4]: the trial a grid study in\n"
      "DIR ran for that cell and controller, again: DIR/scenario.yaml, the cell's offset and the\n"
      "study's seed for it. Prints the narrated trial, then its trials.csv row, then 'matches\n"
      "trials.csv' or both rows and the columns that differ (exit 1: the physics is\n"
      "deterministic, so a difference is a bug). --set and --scenario are refused with --from\n"
      "(the study's scenario is what is replayed). Exit 1 also for a simulation fault, as\n"
      "without --from.");
  cmd->callback([args, &exit_code, bus, realtime, watchdog, records] {
    // an option of the CAN backend with the sim backend would be ignored without a word
    for (const CLI::Option* o : {bus[0], bus[1], bus[2], bus[3], realtime, watchdog, records}) {
      if (o->count() > 0 && args->backend != "can") {
        throw ConfigError(o->get_name() + ": only with --backend=can; fix: add --backend=can or " +
                          "drop " + o->get_name());
      }
    }
    args->records_given = records->count() > 0;
    exit_code = args->from.empty() ? run_single(*args) : replay_cell(*args);
  });
}

}  // namespace rg::app
