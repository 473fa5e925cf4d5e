#pragma once
// The pose every run starts from and returns to: the arm at the scenario's home palm position
// (arm.home_palm, held horizontal at a yaw), the hand open in the controller's nominal tip pose
// (Fig. 3, from the scenario's pose.* keys). One place for the controller's configuration, the
// trial, the clutter episode and the emulator, so they cannot drift apart.

#include <array>

#include "control/arm_kinematics.h"
#include "control/arm_swivel.h"
#include "control/grasp_controller_config.h"
#include "control/platform_geometry.h"
#include "control/regrasp_planner.h"

namespace rg {

// The joint angles that put the palm at `palm` [m, world] horizontal at `yaw` [rad]. Throws
// rg::ConfigError naming arm.home_palm when no IK solution reaches it.
ArmVector home_arm_q(const ArmGeometry& arm, const std::array<double, 3>& palm, double yaw);

std::array<double, kArmJoints> to_joint_array(const ArmVector& q);

// The palm's pre-grasp position [m, world], where the straight side approach begins
// (GraspController::plan_approach): `task.approach_distance` behind the grasp pose, itself
// `task.grasp_depth` behind `target` along the heading `yaw`, at the target's height.
Eigen::Vector3d pregrasp_palm(const TaskMotion& task, const std::array<double, 3>& target,
                              double yaw);
// Its joint angles as the controller solves them (a SwivelSelector of `swivel`, so its transit
// there is empty). Throws rg::ConfigError naming task.approach_distance when no IK reaches it.
ArmVector pregrasp_arm_q(const ArmGeometry& arm, const SwivelPolicy& swivel,
                         const Eigen::Vector3d& palm, double yaw);

// The fingertips' surface gap [m] of `kind`'s nominal pose: Fig. 3, (a) the baseline's is the
// object's width plus a clearance, (b) the reflex controllers' that of the wide pose.
double nominal_gap(const NominalPoses& poses, ControllerKind kind);
// The left fingertip's nominal pose (GraspControllerConfig::nominal_tip; the right one is
// mirrored in y): its centre `poses.tip_x` ahead of the palm at the kind's gap; the baseline's
// heading along the base-to-tip direction, the wide pose's `poses.reflex_heading`.
TipTarget nominal_tip(const FingerGeometry& finger, const NominalPoses& poses, ControllerKind kind);

// Both fingers at `tip` (the controller's nominal_tip), each within its joint limits.
std::array<double, kFingerJoints> open_hand_q(const FingerGeometry& finger, const TipTarget& tip);

}  // namespace rg
