#include "control/home_pose.h"

#include <cmath>
#include <string>

#include "control/arm_ik.h"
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

double nominal_gap(const NominalPoses& poses, ControllerKind kind) {
  return kind == ControllerKind::kBaseline ? poses.baseline_object_width + poses.baseline_clearance
                                           : poses.reflex_gap;
}

TipTarget nominal_tip(const FingerGeometry& finger, const NominalPoses& poses,
                      ControllerKind kind) {
  const double tip_y = 0.5 * nominal_gap(poses, kind) + finger.tip_radius;
  // the fingertip's heading is the base-to-tip direction, so the finger is nearly straight
  const double heading = std::atan2(finger.base_half_spacing - tip_y, poses.tip_x - finger.base_x);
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
