#pragma once
// How far a geom reaches: the half extents of a box in its own frame that encloses it, and from
// them its axis-aligned box in the world. The contact prefilter's oriented boxes and the grid
// study's start-clearance check (which cells start with the object inside the hand) use them.

#include <mujoco/mujoco.h>

namespace rg {

// Half extents of a box in the geom's frame that encloses it; false when none is known (planes,
// height fields and meshes, whose frames MuJoCo does not describe in size[]).
bool geom_local_half_extents(const mjModel* m, int g, double e[3]);

// The geom's world axis-aligned bounding box after mj_kinematics: its oriented box's projection,
// or its bounding sphere when no box is known.
void geom_world_aabb(const mjModel* m, const mjData* d, int g, double lo[3], double hi[3]);

}  // namespace rg
