#include "render/overlay.h"

#include <cmath>
#include <cstdio>

#include "sim/tof_sensor.h"

namespace rg {
namespace {

constexpr float kRayActive[4] = {1.0f, 0.35f, 0.05f, 1.0f};
constexpr float kRayIdle[4] = {0.2f, 0.75f, 1.0f, 0.8f};
constexpr float kContact[4] = {1.0f, 0.9f, 0.1f, 1.0f};
constexpr float kForce[4] = {0.1f, 0.9f, 0.2f, 1.0f};
constexpr double kRayWidth = 0.0015;      // [m] capsule radius of a drawn ray
constexpr double kContactRadius = 0.006;  // [m]
constexpr double kArrowWidth = 0.004;     // [m]

mjvGeom* next_geom(mjvScene* scene) {
  if (scene->ngeom >= scene->maxgeom) return nullptr;
  mjvGeom* g = scene->geoms + scene->ngeom++;
  mjv_initGeom(g, mjGEOM_NONE, nullptr, nullptr, nullptr, nullptr);
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->category = mjCAT_DECOR;
  g->segid = -1;
  return g;
}

void add_connector(mjvScene* scene, int type, double width, const mjtNum from[3],
                   const mjtNum to[3], const float rgba[4]) {
  mjvGeom* g = next_geom(scene);
  if (!g) return;
  mjv_makeConnector(g, type, width, from[0], from[1], from[2], to[0], to[1], to[2]);
  // measured in 2.2.2: an arrow renders half as long as the size[2] mjv_makeConnector sets
  if (type == mjGEOM_ARROW) g->size[2] *= 2;
  for (int i = 0; i < 4; ++i) g->rgba[i] = rgba[i];
}

}  // namespace

Overlay::Overlay(const mjModel* m, double tof_max_range)
    : map_(map_platform(m, "render overlay")), tof_max_range_(tof_max_range) {}

void Overlay::fill_defaults(const mjModel* m, const mjData* d, OverlayState& state) const {
  measure_tof(m, d, map_, tof_max_range_, state.proximity);
  for (int i = 0; i < kNumProximity; ++i) {
    state.field_active[i] = state.proximity[i] < kDefaultFieldThreshold;
  }
  state.phase.clear();
}

void Overlay::add_geoms(const mjModel* m, const mjData* d, const OverlayState& state,
                        mjvScene* scene) const {
  for (int i = 0; rays && i < kNumProximity; ++i) {
    const int site = map_.tof_site[i];
    const mjtNum* p = d->site_xpos + 3 * site;
    const mjtNum* R = d->site_xmat + 9 * site;
    const double len = std::fmax(state.proximity[i], 1e-4);
    const mjtNum end[3] = {p[0] + len * R[2], p[1] + len * R[5], p[2] + len * R[8]};
    add_connector(scene, mjGEOM_CAPSULE, kRayWidth, p, end,
                  state.field_active[i] ? kRayActive : kRayIdle);
  }
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const bool tip1 = con.geom1 == map_.tip_geom[0] || con.geom1 == map_.tip_geom[1];
    const bool tip2 = con.geom2 == map_.tip_geom[0] || con.geom2 == map_.tip_geom[1];
    if (!tip1 && !tip2) continue;
    if (contacts) {
      mjvGeom* g = next_geom(scene);
      if (!g) return;
      const mjtNum size[3] = {kContactRadius, 0, 0};
      mjv_initGeom(g, mjGEOM_SPHERE, size, con.pos, nullptr, kContact);
      g->category = mjCAT_DECOR;
      g->segid = -1;
      g->emission = 0.5f;
    }
    if (!forces) continue;
    // mjContact's force acts on geom2. The arrow shows the force the tip applies to the object
    // and ends at the contact: drawn from there it would vanish inside the object.
    mjtNum local[6], world[3];
    mj_contactForce(m, d, c, local);
    mju_mulMatTVec(world, con.frame, local, 3, 3);
    // impacts reach tens of newtons: cap the length so the arrow stays near the hand
    const mjtNum norm = mju_norm3(world);
    const mjtNum len = std::fmin(force_scale * norm, max_arrow);
    const mjtNum k = norm > 0 ? (tip1 ? len / norm : -len / norm) : 0;
    const mjtNum tail[3] = {con.pos[0] - k * world[0], con.pos[1] - k * world[1],
                            con.pos[2] - k * world[2]};
    if (mju_dist3(con.pos, tail) > 1e-4) {
      add_connector(scene, mjGEOM_ARROW, kArrowWidth, tail, con.pos, kForce);
    }
  }
}

std::string Overlay::text(const mjData* d, const OverlayState& state) {
  char line[64];
  std::snprintf(line, sizeof(line), "t = %.3f s", d->time);
  return state.phase.empty() ? std::string(line) : std::string(line) + "   " + state.phase;
}

}  // namespace rg
