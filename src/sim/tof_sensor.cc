#include "sim/tof_sensor.h"

#include <cmath>

namespace rg {
namespace {

// mj_ray's own exclusions (MuJoCo 2.2.2 ray_eliminate, with geomgroup = NULL, flg_static = 1)
bool ray_ignores(const mjModel* m, int geom, int body_exclude) {
  if (m->geom_bodyid[geom] == body_exclude) return true;
  const int mat = m->geom_matid[geom];
  return mat < 0 ? m->geom_rgba[4 * geom + 3] == 0 : m->mat_rgba[4 * mat + 3] == 0;
}

// True when no point of the geom's bounding sphere lies on the ray within `range`: the geom can
// neither be hit nor hide a hit the sensor reports (hits beyond range read max range anyway).
// The 1e-9 margin is far above the rounding of MuJoCo's ray-geom intersections, so a skipped
// geom is one mj_ray would have found no reportable hit on.
bool out_of_reach(const mjModel* m, const mjData* d, int geom, const mjtNum origin[3],
                  const mjtNum dir[3], double range) {
  const mjtNum r = m->geom_rbound[geom];
  if (r <= 0) return false;  // planes: unbounded
  const mjtNum* c = d->geom_xpos + 3 * geom;
  const mjtNum w[3] = {c[0] - origin[0], c[1] - origin[1], c[2] - origin[2]};
  const mjtNum margin = r + 1e-9;
  const mjtNum dist = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (dist - margin > range) return true;  // all of it beyond range
  const mjtNum along = w[0] * dir[0] + w[1] * dir[1] + w[2] * dir[2];
  if (along < -margin) return true;  // all of it behind the emitter
  const mjtNum off[3] = {w[0] - along * dir[0], w[1] - along * dir[1], w[2] - along * dir[2]};
  return off[0] * off[0] + off[1] * off[1] + off[2] * off[2] > margin * margin;  // ray passes by
}

}  // namespace

// mj_ray's loop (same geoms, same order, same nearest-hit rule), minus the geoms out of reach:
// bitwise the same readings at a fraction of the intersection tests (test/sim/tof_sensor_test).
void measure_tof(const mjModel* m, const mjData* d, const PlatformMap& map, double max_range,
                 std::array<double, kNumProximity>& distance) {
  for (int i = 0; i < kNumProximity; ++i) {
    const int site = map.tof_site[i];
    const mjtNum* origin = d->site_xpos + 3 * site;
    const mjtNum* mat = d->site_xmat + 9 * site;
    const mjtNum dir[3] = {mat[2], mat[5], mat[8]};  // the site's z axis in world
    const int exclude = m->site_bodyid[site];
    mjtNum hit = -1;
    for (int g = 0; g < m->ngeom; ++g) {
      if (ray_ignores(m, g, exclude) || out_of_reach(m, d, g, origin, dir, max_range)) continue;
      mjtNum x;
      if (m->geom_type[g] == mjGEOM_MESH) {
        x = mj_rayMesh(m, d, g, origin, dir);
      } else if (m->geom_type[g] == mjGEOM_HFIELD) {
        x = mj_rayHfield(m, d, g, origin, dir);
      } else {
        x = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, origin,
                        dir, m->geom_type[g]);
      }
      if (x >= 0 && (x < hit || hit < 0)) hit = x;
    }
    distance[i] = (hit < 0 || hit > max_range) ? max_range : hit;
  }
}

}  // namespace rg
