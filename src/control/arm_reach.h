#pragma once
// Whether the arm can follow a whole palm trajectory: every sample, at the tracker's rate, run
// through the same swivel rule the tracker uses (arm_swivel.h). A plan is checked before it is
// executed, so a segment that leaves the workspace is replanned or reported, never discovered
// by the tracker holding the arm.

#include <Eigen/Core>

#include "control/arm_swivel.h"
#include "control/cartesian_trajectory.h"

namespace rg {

struct TrajectoryReach {
  bool reachable = true;
  double first_unreachable_time = -1.0;                         // [s] from the trajectory's start
  Eigen::Vector3d first_unreachable = Eigen::Vector3d::Zero();  // palm there [m], world
  ArmIkStatus status = ArmIkStatus::kOk;                        // why
  int unreachable_samples = 0;
  int swivel_jumps = 0;
  double min_margin = 0.0;  // [rad] smallest joint-limit margin met on the way
  double end_swivel = 0.0;  // [rad] at the end (the next segment's start)
  // peak over the samples of |qd_i| / qd_max_i (ArmGeometry::qd_max), swivel jumps left out
  double peak_speed_ratio = 0.0;
};

// samples t = 0, dt, ..., duration (and the end) with `selector`'s state as the start.
TrajectoryReach check_trajectory_reach(const ArmGeometry& arm, const CartesianTrajectory& path,
                                       double dt, SwivelSelector selector);

// The path with every segment's duration multiplied by factor (>= 1 slows it down).
CartesianTrajectory scaled_in_time(const CartesianTrajectory& path, double factor);

// The path slowed down until no joint exceeds `speed_fraction` of its speed limit (the PD of
// eq. 1 tracks a fast joint with a lag: near the shoulder axis a palm line asks for large
// q1 rates), checked as check_trajectory_reach; `reach` is the check of the path returned.
CartesianTrajectory fit_joint_speeds(const ArmGeometry& arm, const CartesianTrajectory& path,
                                     double dt, const SwivelSelector& selector,
                                     double speed_fraction, TrajectoryReach& reach);

// A via point for a palm move from a to b that would pass near the shoulder's vertical axis
// (there a horizontal palm is out of reach, or reached only with the elbow swung low): in front
// of the shoulder, at least kFrontOfShoulderX [m] ahead of it, half way across, at height z.
inline constexpr double kFrontOfShoulderX = 0.35;
Eigen::Vector3d front_of_shoulder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double z);

}  // namespace rg
