#include "control/finger_ik.h"

#include <algorithm>
#include <cmath>

namespace rg {

FingerIkResult solve_finger_ik(const FingerGeometry& g, Finger finger, double tip_x, double tip_y,
                               double heading) {
  // mirror the right finger onto the left: local y' = side * y, flexion turns towards -y'
  const double side = finger_side(finger);
  const double y = side * tip_y;
  const double l1 = g.proximal, l2 = g.middle;
  // DIP joint from the tip and the heading; the heading turns the distal link towards -y'
  const double dip_x = tip_x - g.distal * std::cos(heading);
  const double dip_y = y + g.distal * std::sin(heading);
  const double vx = dip_x - (g.base_x + g.abd_to_mcp);
  const double vy = dip_y - g.base_half_spacing;
  double dist = std::hypot(vx, vy);
  FingerIkResult r;
  r.reachable = dist <= l1 + l2 && dist >= std::abs(l1 - l2);
  dist = std::clamp(dist, std::abs(l1 - l2) + 1e-9, l1 + l2 - 1e-9);
  const double c = std::clamp((dist * dist - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0);
  const double q_pip = std::acos(c);
  const double beta = std::atan2(vy, vx);
  // link headings (local, CCW positive): phi1 = -q_mcp, phi2 = phi1 - q_pip, phi3 = -heading
  const double phi1 = beta + std::atan2(l2 * std::sin(q_pip), l1 + l2 * std::cos(q_pip));
  const double q_mcp = -phi1;
  const double q_dip = heading - q_mcp - q_pip;
  r.q << 0.0, q_mcp, q_pip, q_dip;
  return r;
}

FingerIkResult solve_finger_ik_within_limits(const FingerGeometry& g, Finger finger, double tip_x,
                                             double tip_y, double preferred) {
  auto within = [&](const FingerIkResult& r) {
    for (int j = 0; j < kFingerJointsPerFinger; ++j) {
      if (r.q[j] < g.q_min[j] || r.q[j] > g.q_max[j]) return false;
    }
    return r.reachable;
  };
  for (int k = 0; k <= 100; ++k) {
    for (double sign : {1.0, -1.0}) {
      const FingerIkResult r =
          solve_finger_ik(g, finger, tip_x, tip_y, preferred + sign * 0.01 * k);
      if (within(r)) return r;
    }
  }
  return solve_finger_ik(g, finger, tip_x, tip_y, preferred);
}

double finger_heading(const FingerVector& q) { return q[kMcp] + q[kPip] + q[kDip]; }

}  // namespace rg
