#include "control/finger_ik.h"

#include <Eigen/Cholesky>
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

namespace {

// The nearest tip position the finger reaches inside its joint limits: projected Gauss-Newton on
// the planar chain (MCP, PIP, DIP; abduction at zero), the tip position first and the preferred
// heading as a weak secondary goal. The bounds make the problem non-convex, so it starts from the
// clamped unconstrained solution and from a coarse grid over the joint ranges and keeps the best.
FingerIkResult nearest_within_limits(const FingerGeometry& g, Finger finger, double tip_x,
                                     double tip_y, double preferred) {
  constexpr double kHeadingWeight = 1e-4;  // [m/rad]: 1 rad of heading weighs like 0.1 mm
  constexpr double kDamping = 1e-8;
  constexpr int kGrid =
      5;  // starts per joint (hand.xml's +-pi/2 ranges: 4 missed the best by 3 mm)
  auto clamp_to_limits = [&](FingerVector& q) {
    for (int j = 0; j < kFingerJointsPerFinger; ++j)
      q[j] = std::clamp(q[j], g.q_min[j], g.q_max[j]);
  };
  const Eigen::Vector2d target(tip_x, tip_y);
  auto cost = [&](const FingerVector& q) {
    const Eigen::Vector2d e = target - finger_forward_kinematics(g, finger, q).tip.head<2>();
    const double h = kHeadingWeight * (preferred - finger_heading(q));
    return e.squaredNorm() + h * h;
  };
  auto descend = [&](FingerVector q) {
    for (int it = 0; it < 60; ++it) {
      const FingerFrames frames = finger_forward_kinematics(g, finger, q);
      const FingerJacobian jac = fingertip_jacobian(frames);
      Eigen::Vector3d e;
      e << target - frames.tip.head<2>(), kHeadingWeight * (preferred - finger_heading(q));
      Eigen::Matrix3d j;
      j.topRows<2>() = jac.block<2, 3>(0, kMcp);
      j.row(2).setConstant(kHeadingWeight);
      const Eigen::Vector3d dq = (j.transpose() * j + kDamping * Eigen::Matrix3d::Identity())
                                     .ldlt()
                                     .solve(j.transpose() * e);
      // projected step, halved until the cost decreases (the bounds can make a full step worse)
      const double c0 = cost(q);
      FingerVector next = q;
      double step = 1.0;
      for (; step > 1e-3; step *= 0.5) {
        next = q;
        next.tail<3>() += step * dq;
        clamp_to_limits(next);
        if (cost(next) < c0) break;
      }
      if (step <= 1e-3 || (next - q).norm() < 1e-10) break;
      q = next;
    }
    return q;
  };
  FingerVector best = solve_finger_ik(g, finger, tip_x, tip_y, preferred).q;
  clamp_to_limits(best);
  best = descend(best);
  double best_cost = cost(best);
  for (int a = 0; a < kGrid; ++a) {
    for (int b = 0; b < kGrid; ++b) {
      for (int c = 0; c < kGrid; ++c) {
        FingerVector q = FingerVector::Zero();
        const int idx[3] = {a, b, c};
        for (int k = 0; k < 3; ++k) {
          const int j = kMcp + k;
          q[j] = g.q_min[j] + (idx[k] + 0.5) / kGrid * (g.q_max[j] - g.q_min[j]);
        }
        q = descend(q);
        const double qc = cost(q);
        if (qc < best_cost) best_cost = qc, best = q;
      }
    }
  }
  FingerIkResult r;
  r.q = best;
  r.reachable = false;
  r.miss = (target - finger_forward_kinematics(g, finger, best).tip.head<2>()).norm();
  return r;
}

}  // namespace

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
  return nearest_within_limits(g, finger, tip_x, tip_y, preferred);
}

double finger_heading(const FingerVector& q) { return q[kMcp] + q[kPip] + q[kDip]; }

}  // namespace rg
