#include "sim/tof_sensor.h"

namespace rg {

void measure_tof(const mjModel* m, const mjData* d, const PlatformMap& map, double max_range,
                 std::array<double, kNumProximity>& distance) {
  for (int i = 0; i < kNumProximity; ++i) {
    const int site = map.tof_site[i];
    const mjtNum* origin = d->site_xpos + 3 * site;
    const mjtNum* mat = d->site_xmat + 9 * site;
    const mjtNum dir[3] = {mat[2], mat[5], mat[8]};  // the site's z axis in world
    int geom = -1;
    const mjtNum hit = mj_ray(m, d, origin, dir, nullptr, 1, m->site_bodyid[site], &geom);
    distance[i] = (hit < 0 || hit > max_range) ? max_range : hit;
  }
}

}  // namespace rg
