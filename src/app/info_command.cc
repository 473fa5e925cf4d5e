#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "results/results_dir.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_schema.h"
#include "sim/data_paths.h"
#include "sim/model_export.h"
#include "sim/model_report.h"
#include "sim/platform_map.h"
#include "sim/scene_builder.h"

namespace rg::app {
namespace {

int run_info(const std::string& model_path, const ScenarioArgs& args, const std::string& save_xml,
             bool force) {
  Scenario s;
  if (!args.scenario.empty()) s = load_scenario(args.scenario, args.overrides);
  // before the model is built: never an input, never a study's file
  if (!save_xml.empty()) {
    std::vector<std::string> inputs = scenario_inputs(args.scenario, s.model.scene);
    inputs.push_back(model_path);
    check_single_output(save_xml, "--save-xml", inputs, force);
  }
  std::vector<ModelFileEntry> files;
  ModelPtr model =
      model_path.empty() ? build_model(s, &files) : load_model_file(model_path, &files);
  std::printf("model: %s  ", model_path.empty() ? s.model.scene.c_str() : model_path.c_str());
  print_model_totals(stdout, model.get());
  std::printf("\n");
  // the files the model read, resolved (docs/cli.md "Model files"): relative to the data root
  std::printf("\nmodel files (data root %s):\n", data_root().c_str());
  for (const ModelFileEntry& f : files) {
    std::printf("  %-40s %7zu bytes  fnv1a64 %s\n", f.path.c_str(), f.bytes, f.fnv1a64.c_str());
  }
  print_model_elements(stdout, model.get());
  std::printf("\nproximity channels, eq. (2) order:");
  for (const char* n : kTofSiteNames) std::printf(" %s", n);
  std::printf(
      "\n\nrates: physics %.0f Hz, arm PD %.0f Hz, finger PD %.0f Hz, sensors %.0f Hz, "
      "controller %.0f Hz\n",
      1.0 / s.model.timestep, s.rates.arm_pd_hz, s.rates.finger_pd_hz, s.rates.sensor_hz,
      s.rates.controller_hz);
  if (!save_xml.empty()) {
    save_composed_model(model.get(), s, save_xml);
    std::printf("\nwrote the composed model to %s\n", save_xml.c_str());
  }
  return 0;
}

int run_keys() {
  for (const auto& k : scenario_keys()) std::printf("%-28s %s\n", k.name.c_str(), k.doc.c_str());
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::string model;
    ScenarioArgs scenario;
    std::string save_xml;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("info", "joints, actuators, cables, sensors and rates of a model");
  cmd->add_option("--model", args->model, "MJCF file (default: the scenario's scene)");
  add_scenario_options(cmd, args->scenario, false);
  cmd->add_option("--save-xml", args->save_xml,
                  "write the composed model (scene + object on the table) to one MJCF file, e.g. "
                  "for mujoco-testspeed");
  cmd->add_flag("--force", args->force, "replace an existing --save-xml file (never a study's)");
  cmd->callback([args, &exit_code] {
    exit_code = run_info(args->model, args->scenario, args->save_xml, args->force);
  });
}

void add_keys_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("keys", "every scenario key with its meaning, unit and range");
  cmd->callback([&exit_code] { exit_code = run_keys(); });
}

}  // namespace rg::app
