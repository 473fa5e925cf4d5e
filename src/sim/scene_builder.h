#pragma once
// Composes the MJCF a run simulates: the scenario's scene file (robot + environment) plus its
// objects, each a models/objects/<kind>.xml fragment inside a free body. The top-level document
// and every file the model reads (found by the one rule of sim/model_files.h) live in a MuJoCo
// VFS, so models/ stays read-only.
// Object size, mass and friction are then set on the compiled mjModel (the usual MuJoCo pattern
// for parameter sweeps), so the object files remain the single source of their geometry.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/model_files.h"

namespace rg {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

struct ObjectSpec {
  std::string name;  // body name in the model ("object" for the single-object studies)
  std::string kind;  // models/objects/<kind>.xml
  double scale = 1.0;
  double mass = 0.0;      // 0 keeps the file's
  double friction = 0.0;  // 0 keeps the file's
};

// Compiles the scene with `objects` added; throws ConfigError naming the file and the fix.
// `extra_worldbody` is MJCF inserted into <worldbody> (fixtures for tests, props);
// `surface_friction` > 0 replaces the support surfaces' friction (scene.surface_friction);
// `files_read`, when given, receives every file the model read (for `info` and the results);
// `scene_key` is how messages name the scene's path (scene_key_label: where it was given).
ModelPtr build_model(const std::string& scene_path, const std::vector<ObjectSpec>& objects,
                     double timestep, const std::string& extra_worldbody = "",
                     double surface_friction = 0.0,
                     std::vector<ModelFileEntry>* files_read = nullptr,
                     const std::string& scene_key = "model.scene");
// The scenario's scene with its one object (body "object").
ModelPtr build_model(const Scenario& scenario, std::vector<ModelFileEntry>* files_read = nullptr);

// Height of the object's lowest point below its body origin [m] (positive), from its geoms.
double object_bottom_depth(const mjModel* m, int body_id);

// Loads any MJCF file (for `reflexgrasp info --model`) by the same rule; throws ConfigError.
ModelPtr load_model_file(const std::string& path,
                         std::vector<ModelFileEntry>* files_read = nullptr);

// Routes MuJoCo's warning/error callbacks away from stdout and MUJOCO_LOG.TXT: warnings are
// read from mjData::warning by the backend; errors become exceptions. Idempotent.
void install_mujoco_handlers();

}  // namespace rg
