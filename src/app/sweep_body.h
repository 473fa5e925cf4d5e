#pragma once
// What the commands of the sweeps of grid studies (bandwidth, prob, tune) share around their
// study: the scenario at the sweep's grid step, the grid options every variant runs with, and
// the speed and output lines after the table.

#include <string>

#include "app/commands.h"
#include "scenario/scenario.h"
#include "study/grid_study.h"

namespace rg::app {

// --scenario and --set, with grid.step replaced by the sweep's (coarse by default)
Scenario sweep_scenario(const ScenarioArgs& args, double step);
// the options of each grid study of the sweep; `controllers` comma-separated (empty: the
// scenario's grid.controllers)
GridStudyOptions sweep_grid_options(const ScenarioArgs& scenario, const std::string& controllers,
                                    int jobs, const std::string& out, bool quiet);
// "speed: N trials in S s wall (R resumed), J jobs" and "wrote DIR/<outputs>"
void print_sweep_footer(int trials_run, double wall_s, int trials_resumed, int jobs,
                        const std::string& out_dir, const std::string& outputs);

}  // namespace rg::app
