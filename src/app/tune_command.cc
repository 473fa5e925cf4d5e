// `reflexgrasp tune`: Table I optimised for a controller's success area with NLopt, the best
// written as a scenario file (study/tune_study.h).

#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/sweep_body.h"
#include "scenario/scenario_loader.h"
#include "study/tune_study.h"

namespace rg::app {

void add_tune_command(CLI::App& app, int& exit_code) {
  struct Args {
    ScenarioArgs scenario;
    TuneOptions study;
    std::string params;
    int jobs = 1;
    std::string out;
    bool quiet = false;
    double step = 0.025;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "tune", "optimise Table I's thresholds and stiffnesses for a controller's success area");
  add_scenario_options(cmd, args->scenario, true);
  cmd->add_option("--budget", args->study.budget, "trials to spend (evaluations x grid cells)")
      ->required()
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--params", args->params,
                  "comma-separated scenario keys (default: Table I's 15, reflex.d_out_thresh ... "
                  "reflex.t_fail)");
  cmd->add_option("--algorithm", args->study.algorithm, "bobyqa (default) | crs2 (NLopt)");
  cmd->add_option("--range-factor", args->study.range_factor,
                  "search [v / f, v * f] around each value v (K_*: 10) (default 2)")
      ->check(CLI::Range(1.000001, 100.0));
  cmd->add_option("--controller", args->study.controller, "whose area is tuned (default full)");
  cmd->add_option("--jobs", args->jobs, "parallel trials (one MuJoCo data each)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--out", args->out, "output directory (tuned.yaml, tune.csv, evals/)")
      ->required();
  cmd->add_option("--step", args->step, "tuning grid cell size [m] (default 0.025, coarse)")
      ->check(CLI::Range(0.001, 0.2));
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->callback([args, &exit_code] {
    Scenario s = load_scenario(args->scenario.scenario, args->scenario.overrides);
    TuneOptions o = args->study;
    o.output_step = s.grid.step;  // tuned.yaml keeps the scenario's own grid
    s.grid.step = args->step;
    o.params = split_list(args->params, "--params");
    o.grid = sweep_grid_options(args->scenario, "", args->jobs, args->out, args->quiet);
    const TuneReport report = run_tune_study(s, o);
    print_tune_report(stdout, report);
    print_sweep_footer(report.trials_run, report.wall_s, report.trials_resumed, o.grid.jobs,
                       o.grid.out_dir,
                       "{tuned.yaml,tune.csv,tune.json,tune.png,tune.svg} and evals/");
    exit_code = 0;
  });
}

}  // namespace rg::app
