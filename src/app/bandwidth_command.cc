// `reflexgrasp bandwidth`: success area per controller against loop rate, sensor rate and
// sensing latency (study/bandwidth_study.h).

#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/sweep_body.h"
#include "scenario/scenario_loader.h"
#include "study/bandwidth_study.h"

namespace rg::app {

void add_bandwidth_command(CLI::App& app, int& exit_code) {
  struct Args {
    ScenarioArgs scenario;
    SweepArgs sweep;
    BandwidthOptions study;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "bandwidth",
      "success area per controller against reflex loop rate, sensor rate and sensing latency");
  add_scenario_options(cmd, args->scenario, true);
  add_sweep_options(cmd, args->sweep, "grid.controllers");
  cmd->add_option("--controller-rates", args->study.controller_hz,
                  "rates.controller_hz values [Hz] (default 30,100,300,1000)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--sensor-rates", args->study.sensor_hz,
                  "rates.sensor_hz values [Hz] (default 50,200,1000)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--latencies", args->study.latency_ms,
                  "sensing latency added to sensors.tof_latency and sensors.force_latency [ms] "
                  "(default 0,10,25,50)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--approach-speeds", args->study.approach_speed,
                  "task.approach_speed values [m/s]: every point above runs at each (default: "
                  "the scenario's); the approach's acceleration is task.approach_acceleration")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 5.0));
  cmd->callback([args, &exit_code] {
    const Scenario s = sweep_scenario(args->scenario, args->sweep.step);
    BandwidthOptions o = args->study;
    o.grid = sweep_grid_options(args->scenario, args->sweep.controllers, args->sweep.jobs,
                                args->sweep.out, args->sweep.quiet);
    const BandwidthReport report = run_bandwidth_study(s, o);
    print_bandwidth_table(stdout, report);
    print_sweep_footer(report.trials_run, report.wall_s, report.trials_resumed, o.grid.jobs,
                       o.grid.out_dir,
                       "{bandwidth.csv,bandwidth.json,bandwidth.png,bandwidth.svg} and one grid "
                       "study per variant");
    exit_code = 0;
  });
}

}  // namespace rg::app
