#include "control/home_pose.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "control/arm_ik.h"
#include "control/arm_swivel.h"
#include "control/controller_table.h"
#include "control/finger_ik.h"
#include "core/error.h"

namespace rg {

ArmVector home_arm_q(const ArmGeometry& arm, const std::array<double, 3>& palm, double yaw) {
  const ArmIkResult home = solve_arm_ik_horizontal(arm, Eigen::Vector3d(palm.data()), yaw);
  if (!home.success) {
    throw ConfigError(std::string("arm.home_palm: no IK solution (") + to_string(home.status) +
                      "); choose a palm position inside the workspace");
  }
  return home.q;
}

std::array<double, kArmJoints> to_joint_array(const ArmVector& q) {
  std::array<double, kArmJoints> out{};
  for (int i = 0; i < kArmJoints; ++i) out[i] = q[i];
  return out;
}

Eigen::Vector3d pregrasp_palm(const TaskMotion& task, const std::array<double, 3>& target,
                              double yaw) {
  const Eigen::Vector3d axis(std::cos(yaw), std::sin(yaw), 0.0);
  return Eigen::Vector3d(target.data()) - (task.grasp_depth + task.approach_distance) * axis;
}

ArmVector pregrasp_arm_q(const ArmGeometry& arm, const SwivelPolicy& swivel,
                         const Eigen::Vector3d& palm, double yaw) {
  SwivelSelector selector(swivel);
  const ArmIkResult r = selector.solve(arm, palm, yaw, 0.0);
  if (!r.success) {
    char at[64];
    std::snprintf(at, sizeof(at), "(%.3f, %.3f, %.3f) m", palm.x(), palm.y(), palm.z());
    throw ConfigError(std::string("task.approach_distance: the pre-grasp ") + at +
                      " has no IK solution (" + to_string(r.status) +
                      "); fix: a shorter approach or a nearer target");
  }
  return r.q;
}

double nominal_gap(const NominalPoses& poses, ControllerKind kind) {
  return controller_spec(kind).pose == NominalPose::kObjectWidth
             ? poses.baseline_object_width + poses.baseline_clearance
             : poses.reflex_gap;
}

TipTarget nominal_tip(const FingerGeometry& finger, const NominalPoses& poses,
                      ControllerKind kind) {
  const double tip_y = 0.5 * nominal_gap(poses, kind) + finger.tip_radius;
  // the baseline's fingertip heads along the base-to-tip direction (that finger nearly straight);
  // the wide pose's is its own key (the same line by default, not the demo's 0.5 rad outward turn)
  const double heading =
      controller_spec(kind).pose == NominalPose::kObjectWidth
          ? std::atan2(finger.base_half_spacing - tip_y, poses.tip_x - finger.base_x)
          : poses.reflex_heading;
  return {poses.tip_x, tip_y, heading};
}

std::array<double, kFingerJoints> open_hand_q(const FingerGeometry& finger, const TipTarget& tip) {
  std::array<double, kFingerJoints> q{};
  for (Finger f : {kLeft, kRight}) {
    const FingerVector fq =
        solve_finger_ik_within_limits(finger, f, tip.x, finger_side(f) * tip.y, tip.heading).q;
    for (int j = 0; j < kFingerJointsPerFinger; ++j) q[f * kFingerJointsPerFinger + j] = fq[j];
  }
  return q;
}

}  // namespace rg
