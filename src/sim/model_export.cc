#include "sim/model_export.h"

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "sim/scene_builder.h"

namespace rg {

void save_composed_model(const mjModel* model, const Scenario& s, const std::string& path) {
  ModelPtr copy(mj_copyModel(nullptr, model));
  const int body = mj_name2id(copy.get(), mjOBJ_BODY, "object");
  if (body >= 0) {
    // the pose SimBackend::place_object gives it: a free body's initial pose is its body pose
    mjtNum* pos = copy->body_pos + 3 * body;
    pos[0] = s.task.target_xy[0] + s.object.offset[0];
    pos[1] = s.task.target_xy[1] + s.object.offset[1];
    pos[2] = s.scene.surface_z + object_bottom_depth(copy.get(), body) + 1e-4;
    mjtNum* quat = copy->body_quat + 4 * body;
    quat[0] = std::cos(s.object.yaw / 2);
    quat[1] = 0;
    quat[2] = 0;
    quat[3] = std::sin(s.object.yaw / 2);
  }
  char error[1024] = "";
  // written beside `path` and renamed over it once checked: a refused save leaves `path` as it was
  AtomicFile file(path);
  if (!mj_saveLastXML(file.temp_path().c_str(), copy.get(), error, sizeof(error))) {
    throw IoError(path + ": cannot save the composed model (" + std::string(error) +
                  "); fix: a path in an existing, writable directory");
  }
  // MuJoCo 2.2.2 writes geometry edits back but recomputes masses from the geoms, so a mass or
  // inertia set on the compiled model (object.mass, object.scale) would be silently lost
  // (absolute: a relative model path would name a file under the data root)
  const ModelPtr saved = load_model_file(std::filesystem::absolute(file.temp_path()).string());
  for (int b = 0; b < model->nbody; ++b) {
    bool same = std::abs(saved->body_mass[b] - model->body_mass[b]) <= 1e-6 * model->body_mass[b];
    for (int k = 0; k < 3; ++k) {
      same = same && std::abs(saved->body_inertia[3 * b + k] - model->body_inertia[3 * b + k]) <=
                         1e-5 * model->body_inertia[3 * b + k] + 1e-12;
    }
    if (!same) {
      throw ConfigError(path + ": body '" + std::string(mj_id2name(model, mjOBJ_BODY, b)) +
                        "' has a mass or inertia MJCF cannot carry (set by object.mass or " +
                        "object.scale); save with the object file's own mass and scale 1");
    }
  }
  file.commit();
}

}  // namespace rg
