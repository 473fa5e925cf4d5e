// `reflexgrasp prob`: the grid study repeated under seeded variation, a success probability per
// cell and an expected area per controller (study/probability_study.h).

#include <cstdio>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/sweep_body.h"
#include "core/error.h"
#include "scenario/scenario_loader.h"
#include "study/probability_study.h"

namespace rg::app {
namespace {

std::array<double, 2> parse_range(const std::string& text, const std::string& flag) {
  std::istringstream in(text);
  double lo = 0, hi = 0;
  char colon = 0;
  if (!(in >> lo >> colon >> hi) || colon != ':' || !in.eof()) {
    throw ConfigError(flag + " " + printable(text) + ": expected LO:HI; fix: e.g. " + flag +
                      " 0.6:1.0");
  }
  return {lo, hi};
}

}  // namespace

void add_prob_command(CLI::App& app, int& exit_code) {
  struct Args {
    ScenarioArgs scenario;
    SweepArgs sweep;
    ProbabilityOptions study;
    std::string friction = "0.6:1.0", surface_friction = "0.3:0.5";
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "prob", "success probability per cell: the grid study repeated under seeded variation");
  add_scenario_options(cmd, args->scenario, true);
  add_sweep_options(cmd, args->sweep, "grid.controllers");
  cmd->add_option("--repeats", args->study.repeats, "repeats of the whole grid study (default 10)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--tof-noise", args->study.tof_noise_std,
                  "sensors.tof_noise_std of every repeat [m] (default 0.002)")
      ->check(CLI::Range(0.0, 0.1));
  cmd->add_option("--force-noise", args->study.force_noise_std,
                  "sensors.force_noise_std of every repeat [N] (default 0.05)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--placement", args->study.placement,
                  "object placement +- per trial in x and y [m] (default 0.002)")
      ->check(CLI::Range(0.0, 0.05));
  cmd->add_option("--yaw-deg", args->study.yaw_deg, "object yaw +- per trial [deg] (default 15)")
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--friction", args->friction,
                  "object.friction (against the fingertips) drawn per repeat in LO:HI "
                  "(default 0.6:1.0)");
  cmd->add_option("--surface-friction", args->surface_friction,
                  "scene.surface_friction drawn per repeat in LO:HI (default 0.3:0.5)");
  cmd->callback([args, &exit_code] {
    const Scenario s = sweep_scenario(args->scenario, args->sweep.step);
    ProbabilityOptions o = args->study;
    o.finger_friction = parse_range(args->friction, "--friction");
    o.surface_friction = parse_range(args->surface_friction, "--surface-friction");
    o.grid = sweep_grid_options(args->scenario, args->sweep.controllers, args->sweep.jobs,
                                args->sweep.out, args->sweep.quiet);
    const ProbabilityReport report = run_probability_study(s, o);
    print_probability_table(stdout, report);
    print_sweep_footer(report.trials_run, report.wall_s, report.trials_resumed, o.grid.jobs,
                       o.grid.out_dir,
                       "{prob_cells.csv,prob_summary.json,prob.png,prob.svg} and repeat_RR/ per "
                       "repeat");
    exit_code = 0;
  });
}

}  // namespace rg::app
