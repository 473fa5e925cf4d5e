#pragma once
// What `reflexgrasp info` prints of a compiled model: its totals, then every joint, actuator,
// cable (fixed tendon) and sensor, one line each. Here, beside the other readers of mjModel, so
// the CLI prints a model without calling MuJoCo itself (docs/design.md, "Layers").

#include <mujoco/mujoco.h>

#include <cstdio>

namespace rg {

// "(timestep 0.002 s, 52 bodies, 97 geoms, mass 12.345 kg)"
void print_model_totals(std::FILE* out, const mjModel* m);
// the joints, actuators, cables and sensors, each section headed by its count
void print_model_elements(std::FILE* out, const mjModel* m);

}  // namespace rg
