#include "app/sweep_body.h"

#include <cstdio>

#include "scenario/scenario_loader.h"

namespace rg::app {

Scenario sweep_scenario(const ScenarioArgs& args, double step) {
  Scenario s = load_scenario(args.scenario, args.overrides);
  s.grid.step = step;
  return s;
}

GridStudyOptions sweep_grid_options(const ScenarioArgs& scenario, const std::string& controllers,
                                    int jobs, const std::string& out, bool quiet) {
  GridStudyOptions o;
  o.scenario_name = scenario.scenario;
  o.controllers = split_list(controllers, "--controllers");
  o.jobs = jobs;
  o.out_dir = out;
  o.progress = !quiet;
  return o;
}

void print_sweep_footer(int trials_run, double wall_s, int trials_resumed, int jobs,
                        const std::string& out_dir, const std::string& outputs) {
  std::printf("speed: %d trials in %.1f s wall (%d resumed), %d jobs\n", trials_run, wall_s,
              trials_resumed, jobs);
  std::printf("wrote %s/%s\n", out_dir.c_str(), outputs.c_str());
}

}  // namespace rg::app
