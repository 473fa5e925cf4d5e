#include "sim/geom_extents.h"

#include <cmath>

namespace rg {

bool geom_local_half_extents(const mjModel* m, int g, double e[3]) {
  const mjtNum* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      e[0] = e[1] = e[2] = s[0];
      return true;
    case mjGEOM_CAPSULE:  // radius s[0], half-length s[1] along the frame's z
      e[0] = e[1] = s[0];
      e[2] = s[1] + s[0];
      return true;
    case mjGEOM_CYLINDER:
      e[0] = e[1] = s[0];
      e[2] = s[1];
      return true;
    case mjGEOM_ELLIPSOID:
    case mjGEOM_BOX:
      e[0] = s[0];
      e[1] = s[1];
      e[2] = s[2];
      return true;
    default:
      return false;
  }
}

void geom_world_aabb(const mjModel* m, const mjData* d, int g, double lo[3], double hi[3]) {
  const mjtNum* c = d->geom_xpos + 3 * g;
  const mjtNum* R = d->geom_xmat + 9 * g;  // row-major: column j is local axis j in world
  double e[3];
  const bool box = geom_local_half_extents(m, g, e);
  for (int i = 0; i < 3; ++i) {
    double half = m->geom_rbound[g];
    if (box)
      half =
          std::abs(R[3 * i]) * e[0] + std::abs(R[3 * i + 1]) * e[1] + std::abs(R[3 * i + 2]) * e[2];
    lo[i] = c[i] - half;
    hi[i] = c[i] + half;
  }
}

}  // namespace rg
