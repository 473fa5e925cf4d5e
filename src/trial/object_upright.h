#pragma once
// Whether an object has an upright: "knocked over" and "set down standing" (trial_record.h) are
// judged by its tilt only when it has one. A round object (the apple: its largest colliding geom
// a sphere) rolls when pushed and is the same object on the table turned any way.

#include <mujoco/mujoco.h>

namespace rg {

// false when the largest (by volume) colliding geom of `body` is a sphere
bool has_upright(const mjModel* m, int body);

}  // namespace rg
