#include <cstdio>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "experiment/grid_study.h"
#include "scenario/scenario_loader.h"

namespace rg::app {
namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

void add_grid_command(CLI::App& app, int& exit_code) {
  struct Args {
    ScenarioArgs scenario;
    std::string controllers;
    int jobs = 1;
    std::string out;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "grid", "the grid success-area study (Fig. 6): every controller on every cell");
  add_scenario_options(cmd, args->scenario, true);
  cmd->add_option("--controllers", args->controllers,
                  "comma-separated, e.g. baseline,partial,full (default: grid.controllers)");
  cmd->add_option("--jobs", args->jobs, "parallel trials (one MuJoCo data each)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--out", args->out, "output directory (trials.csv, summary.json, grid.png)")
      ->required();
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->callback([args, &exit_code] {
    const Scenario s = load_scenario(args->scenario.scenario, args->scenario.overrides);
    GridStudyOptions o;
    o.scenario_name = args->scenario.scenario;
    o.controllers = split(args->controllers);
    o.jobs = args->jobs;
    o.out_dir = args->out;
    o.progress = !args->quiet;
    const GridStudyReport report = run_grid_study(s, o);
    print_summary_table(stdout, report.summary);
    print_speed_report(stdout, report, o.jobs);
    std::printf("wrote %s/{trials.csv,summary.json,grid.png,grid.svg,scenario.yaml}\n",
                o.out_dir.c_str());
    exit_code = 0;
  });
}

}  // namespace rg::app
