#include "sim/fingertip_sensor.h"

#include <cmath>

namespace rg {

void direction_to_angles(const double n[3], double& theta, double& phi) {
  theta = std::atan2(n[0], n[2]);
  phi = std::asin(std::fmax(-1.0, std::fmin(1.0, n[1])));
}

void angles_to_direction(double theta, double phi, double n[3]) {
  n[0] = std::sin(theta) * std::cos(phi);
  n[1] = std::sin(phi);
  n[2] = std::cos(theta) * std::cos(phi);
}

TipMeasurement measure_fingertip(const mjModel* m, const mjData* d, const PlatformMap& map,
                                 int finger, double force_floor) {
  const int tip = map.tip_geom[finger];
  mjtNum force_world[3] = {0, 0, 0};
  mjtNum weighted_pos[3] = {0, 0, 0};
  mjtNum weight = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != tip && c.geom2 != tip) continue;
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    // contact-frame force -> world; it acts on geom2, so flip it when the tip is geom2
    mjtNum world[3];
    mju_mulMatTVec(world, c.frame, local, 3, 3);
    const mjtNum sign = (c.geom1 == tip) ? 1.0 : -1.0;
    for (int k = 0; k < 3; ++k) force_world[k] += sign * world[k];
    const mjtNum normal = std::fabs(local[0]);
    for (int k = 0; k < 3; ++k) weighted_pos[k] += normal * c.pos[k];
    weight += normal;
  }

  TipMeasurement out;
  if (weight <= 0) return out;
  const int site = map.tip_site[finger];
  const mjtNum* centre = d->site_xpos + 3 * site;
  const mjtNum* R = d->site_xmat + 9 * site;  // fingertip frame -> world
  mjtNum rel[3], n[3], f[3];
  for (int k = 0; k < 3; ++k) rel[k] = weighted_pos[k] / weight - centre[k];
  mju_mulMatTVec(n, R, rel, 3, 3);
  if (mju_normalize3(n) < 1e-12) return out;
  mju_mulMatTVec(f, R, force_world, 3, 3);

  double theta = 0, phi = 0;
  direction_to_angles(n, theta, phi);
  // contact frame axes in the fingertip frame: e_theta, e_phi, n
  const double e_theta[3] = {std::cos(theta), 0.0, -std::sin(theta)};
  const double e_phi[3] = {-std::sin(theta) * std::sin(phi), std::cos(phi),
                           -std::cos(theta) * std::sin(phi)};
  out.contact.force = {mju_dot3(f, e_theta), mju_dot3(f, e_phi), mju_dot3(f, n)};
  out.contact.theta = theta;
  out.contact.phi = phi;
  out.contact.in_contact = out.contact.force[2] > force_floor;
  out.force_norm = mju_norm3(f);
  return out;
}

}  // namespace rg
