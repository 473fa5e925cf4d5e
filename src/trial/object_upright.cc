#include "trial/object_upright.h"

#include <cmath>

namespace rg {
namespace {

double volume_of(const mjModel* m, int g) {
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      return 4.0 / 3.0 * M_PI * size[0] * size[0] * size[0];
    case mjGEOM_BOX:
      return 8.0 * size[0] * size[1] * size[2];
    case mjGEOM_CYLINDER:
      return 2.0 * M_PI * size[0] * size[0] * size[1];
    case mjGEOM_CAPSULE:
      return M_PI * size[0] * size[0] * (2.0 * size[1] + 4.0 / 3.0 * size[0]);
    case mjGEOM_ELLIPSOID:
      return 4.0 / 3.0 * M_PI * size[0] * size[1] * size[2];
    default: {  // meshes and the rest: their bounding sphere
      const double r = m->geom_rbound[g];
      return 4.0 / 3.0 * M_PI * r * r * r;
    }
  }
}

}  // namespace

bool has_upright(const mjModel* m, int body) {
  double largest = -1.0;
  bool sphere = false;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual only
    const double v = volume_of(m, g);
    if (v > largest) {
      largest = v;
      sphere = m->geom_type[g] == mjGEOM_SPHERE;
    }
  }
  return !sphere;
}

}  // namespace rg
