#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "experiment/results_dir.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_schema.h"
#include "sim/data_paths.h"
#include "sim/model_export.h"
#include "sim/platform_map.h"
#include "sim/scene_builder.h"

namespace rg::app {
namespace {

const char* joint_type(int t) {
  switch (t) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    default:
      return "hinge";
  }
}

const char* name_of(const mjModel* m, int type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "(unnamed)";
}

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
  const mjModel* m = model.get();
  std::printf("model: %s  (timestep %.4g s, %d bodies, %d geoms, mass %.3f kg)\n",
              model_path.empty() ? s.model.scene.c_str() : model_path.c_str(), m->opt.timestep,
              m->nbody, m->ngeom, m->body_subtreemass[0]);
  // the files the model read, resolved (docs/cli.md "Model files"): relative to the data root
  std::printf("\nmodel files (data root %s):\n", data_root().c_str());
  for (const ModelFileEntry& f : files) {
    std::printf("  %-40s %7zu bytes  fnv1a64 %s\n", f.path.c_str(), f.bytes, f.fnv1a64.c_str());
  }

  std::printf("\njoints (%d):\n", m->njnt);
  for (int j = 0; j < m->njnt; ++j) {
    std::printf(
        "  %-14s %-6s range [%7.3f, %7.3f] rad  armature %.4f  damping %.3f  "
        "frictionloss %.3f\n",
        name_of(m, mjOBJ_JOINT, j), joint_type(m->jnt_type[j]), m->jnt_range[2 * j],
        m->jnt_range[2 * j + 1], m->dof_armature[m->jnt_dofadr[j]],
        m->dof_damping[m->jnt_dofadr[j]], m->dof_frictionloss[m->jnt_dofadr[j]]);
  }
  std::printf("\nactuators (%d):\n", m->nu);
  for (int a = 0; a < m->nu; ++a) {
    const bool tendon = m->actuator_trntype[a] == mjTRN_TENDON;
    const int target = m->actuator_trnid[2 * a];
    std::printf("  %-14s -> %s %-16s torque [%6.2f, %6.2f] N m\n", name_of(m, mjOBJ_ACTUATOR, a),
                tendon ? "cable" : "joint", name_of(m, tendon ? mjOBJ_TENDON : mjOBJ_JOINT, target),
                m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
  }
  std::printf("\ncables (fixed tendons, motor angle = sum coef * joint angle) (%d):\n", m->ntendon);
  for (int t = 0; t < m->ntendon; ++t) {
    std::printf("  %-16s =", name_of(m, mjOBJ_TENDON, t));
    for (int w = m->tendon_adr[t]; w < m->tendon_adr[t] + m->tendon_num[t]; ++w) {
      if (m->wrap_type[w] == mjWRAP_JOINT) {
        std::printf(" %+.3f*%s", m->wrap_prm[w], name_of(m, mjOBJ_JOINT, m->wrap_objid[w]));
      }
    }
    std::printf("\n");
  }
  std::printf("\nsensors (%d):\n", m->nsensor);
  for (int i = 0; i < m->nsensor; ++i) {
    std::printf("  %-14s type %d  cutoff %.3f\n", name_of(m, mjOBJ_SENSOR, i), m->sensor_type[i],
                m->sensor_cutoff[i]);
  }
  std::printf("\nproximity channels, eq. (2) order:");
  for (const char* n : kTofSiteNames) std::printf(" %s", n);
  std::printf(
      "\n\nrates: physics %.0f Hz, arm PD %.0f Hz, finger PD %.0f Hz, sensors %.0f Hz, "
      "controller %.0f Hz\n",
      1.0 / s.model.timestep, s.rates.arm_pd_hz, s.rates.finger_pd_hz, s.rates.sensor_hz,
      s.rates.controller_hz);
  if (!save_xml.empty()) {
    save_composed_model(m, s, save_xml);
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
