#include "control/object_estimate.h"

#include <algorithm>
#include <cmath>

namespace rg {

ContactGeometry contact_geometry(const FingerGeometry& g, const FingerFrames& frames,
                                 const FingertipContact& tip) {
  ContactGeometry c;
  c.in_contact = tip.in_contact;
  if (!tip.in_contact) return c;
  c.point = contact_point(g, frames, tip.theta, tip.phi);
  c.normal = frames.sensor_rotation * contact_direction(tip.theta, tip.phi);
  return c;
}

namespace {

Eigen::Vector3d planar(Eigen::Vector3d v) {
  v.z() = 0.0;
  return v;
}

}  // namespace

ObjectEstimate estimate_object(const std::array<ContactGeometry, 2>& contacts,
                               const std::array<ContactGeometry, 2>& in_surface) {
  ObjectEstimate e;
  std::array<ContactGeometry, 2> c = contacts;
  const int n_contacts = (c[0].in_contact ? 1 : 0) + (c[1].in_contact ? 1 : 0);
  if (n_contacts == 0) return e;
  // a missing contact is replaced by what the other finger's inward ray sees
  for (int f = 0; f < 2; ++f) {
    if (!c[f].in_contact) {
      if (!in_surface[f].in_contact) return e;
      c[f] = in_surface[f];
    }
  }
  e.two_contacts = n_contacts == 2;
  const Eigen::Vector3d pl = planar(c[0].point), pr = planar(c[1].point);
  const Eigen::Vector3d nl = planar(c[0].normal).normalized();
  const Eigen::Vector3d nr = planar(c[1].normal).normalized();
  // p_l - p_r = r (n_r - n_l): least squares for r
  const Eigen::Vector3d dn = nr - nl;
  const double dn2 = dn.squaredNorm();
  if (dn2 > 0.05) {
    e.radius = std::max(0.0, (pl - pr).dot(dn) / dn2);
    e.centre = 0.5 * (pl + e.radius * nl + pr + e.radius * nr);
  } else {
    // nearly parallel normals (both tips pressing one face): the circle through both contacts
    // whose centre lies along the mean normal, at least kMinRadius
    constexpr double kMinRadius = 0.03;
    const Eigen::Vector3d n = (nl + nr).normalized();
    const double half_chord = 0.5 * (pl - pr).norm();
    e.radius = std::max(kMinRadius, half_chord);
    const double depth = std::sqrt(std::max(0.0, e.radius * e.radius - half_chord * half_chord));
    e.centre = 0.5 * (pl + pr) + depth * n;
  }
  e.centre.z() = 0.5 * (c[0].point.z() + c[1].point.z());
  const Eigen::Vector3d chord = (pr - pl).normalized();
  e.antipodal_error = {std::acos(std::clamp(nl.dot(chord), -1.0, 1.0)),
                       std::acos(std::clamp(nr.dot(-chord), -1.0, 1.0))};
  e.valid = true;
  return e;
}

SeenCircle circle_between_tips(const std::array<ContactGeometry, 2>& in_surface, double min_radius,
                               double max_radius) {
  // the rays run across the hand, so the two points are taken as the ends of a diameter
  const double yl = in_surface[kLeft].point.y(), yr = in_surface[kRight].point.y();
  const double r = 0.5 * (yl - yr);
  const double limited = std::clamp(r, min_radius, max_radius);
  return {0.5 * (yl + yr), limited, limited != r};
}

bool palm_ray_beside(const SeenCircle& c) { return std::abs(c.y) >= c.radius; }

double centre_beyond_palm_hit(const SeenCircle& c) {
  // |y| >= r: the palm ray passes beside the circle; its hit is then taken as the centre's depth
  return std::sqrt(std::max(c.radius * c.radius - c.y * c.y, 0.0));
}

}  // namespace rg
