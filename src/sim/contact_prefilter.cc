#include "sim/contact_prefilter.h"

#include <cmath>

#include "sim/geom_extents.h"

namespace rg {
namespace {

// The separating-axis test of two oriented boxes (Gottschalk, Lin, Manocha 1996): true when an
// axis separates them by more than `pad`. A and B are the boxes' rotations (MuJoCo's row-major
// xmat: column j is local axis j in world coordinates), t = centre B - centre A in world.
bool separated(const mjtNum* A, const double ea[3], const mjtNum* B, const double eb[3],
               const double tw[3], double pad) {
  // 1e-9 on |R| keeps the edge-edge axes conservative when two edges are nearly parallel
  constexpr double kEps = 1e-9;
  double R[3][3], AbsR[3][3], t[3];
  for (int i = 0; i < 3; ++i) {
    t[i] = A[0 + i] * tw[0] + A[3 + i] * tw[1] + A[6 + i] * tw[2];  // t in A's frame
    for (int j = 0; j < 3; ++j) {
      R[i][j] = A[0 + i] * B[0 + j] + A[3 + i] * B[3 + j] + A[6 + i] * B[6 + j];
      AbsR[i][j] = std::abs(R[i][j]) + kEps;
    }
  }
  for (int i = 0; i < 3; ++i) {  // A's face normals
    const double rb = eb[0] * AbsR[i][0] + eb[1] * AbsR[i][1] + eb[2] * AbsR[i][2];
    if (std::abs(t[i]) > ea[i] + rb + pad) return true;
  }
  for (int j = 0; j < 3; ++j) {  // B's face normals
    const double ra = ea[0] * AbsR[0][j] + ea[1] * AbsR[1][j] + ea[2] * AbsR[2][j];
    if (std::abs(t[0] * R[0][j] + t[1] * R[1][j] + t[2] * R[2][j]) > ra + eb[j] + pad) return true;
  }
  for (int i = 0; i < 3; ++i) {  // edge x edge: axis A_i x B_j
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ea[i1] * AbsR[i2][j] + ea[i2] * AbsR[i1][j];
      const double rb = eb[j1] * AbsR[i][j2] + eb[j2] * AbsR[i][j1];
      if (std::abs(t[i2] * R[i1][j] - t[i1] * R[i2][j]) > ra + rb + pad) return true;
    }
  }
  return false;
}

// A sphere of radius r at centre offset t (world, from the box's centre) against the box of half
// extents e and rotation R: true when the sphere lies more than `pad` outside the box.
bool sphere_outside_box(const mjtNum* R, const double e[3], const double t[3], double r,
                        double pad) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double local = R[0 + i] * t[0] + R[3 + i] * t[1] + R[6 + i] * t[2];
    const double out = std::abs(local) - e[i];
    if (out > 0) d2 += out * out;
  }
  const double reach = r + pad;
  return d2 > reach * reach;
}

}  // namespace

int contact_prefilter(const mjModel* m, mjData* d, int g1, int g2) {
  // MuJoCo's own filter, which a contact filter callback replaces
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) &&
      !(m->geom_contype[g2] & m->geom_conaffinity[g1])) {
    return 1;
  }
  // the sum of the margins: never less than the margin MuJoCo detects contacts within
  const double pad = m->geom_margin[g1] + m->geom_margin[g2];
  const mjtNum* p1 = d->geom_xpos + 3 * g1;
  const mjtNum* p2 = d->geom_xpos + 3 * g2;
  const double t[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
  const double r1 = m->geom_rbound[g1], r2 = m->geom_rbound[g2];
  if (r1 > 0 && r2 > 0) {
    const double reach = r1 + r2 + pad;
    if (t[0] * t[0] + t[1] * t[1] + t[2] * t[2] > reach * reach) return 1;
  }
  double e1[3], e2[3];
  if (!geom_local_half_extents(m, g1, e1) || !geom_local_half_extents(m, g2, e2)) return 0;
  // a sphere against the other's box: the exact distance is cheaper than 15 axes (the cup's
  // foot spheres on the table are most of the pairs that reach this far)
  if (m->geom_type[g1] == mjGEOM_SPHERE) {
    const double from2[3] = {-t[0], -t[1], -t[2]};
    return sphere_outside_box(d->geom_xmat + 9 * g2, e2, from2, e1[0], pad) ? 1 : 0;
  }
  if (m->geom_type[g2] == mjGEOM_SPHERE) {
    return sphere_outside_box(d->geom_xmat + 9 * g1, e1, t, e2[0], pad) ? 1 : 0;
  }
  return separated(d->geom_xmat + 9 * g1, e1, d->geom_xmat + 9 * g2, e2, t, pad) ? 1 : 0;
}

void install_contact_prefilter() { mjcb_contactfilter = contact_prefilter; }

}  // namespace rg
