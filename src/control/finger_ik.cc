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

// The tip at `target` inside the joint limits, the preferred heading a weak secondary goal.
class LimitedTipProblem {
 public:
  LimitedTipProblem(const FingerGeometry& g, Finger finger, double tip_x, double tip_y,
                    double preferred)
      : g_(g), finger_(finger), target_(tip_x, tip_y), preferred_(preferred) {}

  void clamp_to_limits(FingerVector& q) const {
    for (int j = 0; j < kFingerJointsPerFinger; ++j) {
      q[j] = std::clamp(q[j], g_.q_min[j], g_.q_max[j]);
    }
  }
  double cost(const FingerVector& q) const {
    const Eigen::Vector2d e = target_ - finger_forward_kinematics(g_, finger_, q).tip.head<2>();
    const double h = kHeadingWeight * (preferred_ - finger_heading(q));
    return e.squaredNorm() + h * h;
  }
  double miss(const FingerVector& q) const {
    return (target_ - finger_forward_kinematics(g_, finger_, q).tip.head<2>()).norm();
  }
  // projected damped Gauss-Newton from q
  FingerVector descend(FingerVector q) const {
    for (int it = 0; it < 60; ++it) {
      const FingerFrames frames = finger_forward_kinematics(g_, finger_, q);
      const FingerJacobian jac = fingertip_jacobian(frames);
      Eigen::Vector3d e;
      e << target_ - frames.tip.head<2>(), kHeadingWeight * (preferred_ - finger_heading(q));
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
  }

 private:
  static constexpr double kHeadingWeight = 1e-4;  // [m/rad]: 1 rad of heading weighs like 0.1 mm
  static constexpr double kDamping = 1e-8;
  const FingerGeometry& g_;
  Finger finger_;
  Eigen::Vector2d target_;
  double preferred_;
};

// The nearest tip position the finger reaches inside its joint limits: projected Gauss-Newton on
// the planar chain (MCP, PIP, DIP; abduction at zero). The bounds make the problem non-convex, so
// it starts from the clamped unconstrained solution and from a coarse grid over the joint ranges
// and keeps the best.
FingerIkResult nearest_within_limits(const FingerGeometry& g, Finger finger, double tip_x,
                                     double tip_y, double preferred) {
  constexpr int kGrid =
      5;  // starts per joint (hand.xml's +-pi/2 ranges: 4 missed the best by 3 mm)
  const LimitedTipProblem problem(g, finger, tip_x, tip_y, preferred);
  FingerVector best = solve_finger_ik(g, finger, tip_x, tip_y, preferred).q;
  problem.clamp_to_limits(best);
  best = problem.descend(best);
  double best_cost = problem.cost(best);
  for (int a = 0; a < kGrid; ++a) {
    for (int b = 0; b < kGrid; ++b) {
      for (int c = 0; c < kGrid; ++c) {
        FingerVector q = FingerVector::Zero();
        const int idx[3] = {a, b, c};
        for (int k = 0; k < 3; ++k) {
          const int j = kMcp + k;
          q[j] = g.q_min[j] + (idx[k] + 0.5) / kGrid * (g.q_max[j] - g.q_min[j]);
        }
        q = problem.descend(q);
        const double qc = problem.cost(q);
        if (qc < best_cost) best_cost = qc, best = q;
      }
    }
  }
  FingerIkResult r;
  r.q = best;
  r.reachable = false;
  r.miss = problem.miss(best);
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
