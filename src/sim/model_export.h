#pragma once
// Writes the composed model a scenario simulates (scene + object, composed in a MuJoCo VFS) to
// one standalone MJCF file, for tools outside reflexgrasp (mujoco-testspeed, mujoco-simulate).

#include <mujoco/mujoco.h>

#include <string>

#include "scenario/scenario.h"

namespace rg {

// `model` must be the scenario's model, the last one compiled from XML in this process
// (mj_saveLastXML writes that document, updated with the model's numbers). The object body's pose
// is saved where a trial puts it (task.target_xy + object.offset, standing on the surface), so
// the file's initial state has the cup on the table. Written atomically; throws IoError when
// `path` cannot be written.
void save_composed_model(const mjModel* model, const Scenario& scenario, const std::string& path);

}  // namespace rg
