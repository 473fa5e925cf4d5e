#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "experiment/single_run.h"
#include "scenario/scenario_loader.h"

namespace rg::app {

namespace {

int run_single(const ScenarioArgs& args, const std::string& backend) {
  const Scenario s = load_scenario(args.scenario, args.overrides);
  if (backend == "can") {
    throw ConfigError(
        "--backend=can: the CAN backend is not built yet (issue 5); use --backend=sim");
  }
  const SingleRunReport r = run_single_demo(s, stdout);
  std::printf(
      "\noutcome: palm %.1f mm from the commanded pre-grasp, peak fingertip force %.2f N, "
      "contact L=%s R=%s, simulation %s\n",
      r.palm_error * 1e3, r.peak_tip_force, r.left_contact ? "yes" : "no",
      r.right_contact ? "yes" : "no", r.fault.empty() ? "healthy" : r.fault.c_str());
  return r.fault.empty() ? 0 : 1;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  struct Args {
    ScenarioArgs scenario;
    std::string backend = "sim";
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("run", "one run of a scenario, printed as it goes");
  add_scenario_options(cmd, args->scenario, true);
  cmd->add_option("--backend", args->backend, "sim | can")->check(CLI::IsMember({"sim", "can"}));
  cmd->callback([args, &exit_code] { exit_code = run_single(args->scenario, args->backend); });
}

}  // namespace rg::app
