#pragma once
// The platform's MuJoCo ids, looked up once by name (models/README.md lists the names), and the
// cable coupling matrix read from the model's fixed tendons. Everything the backend and the
// sensor synthesis index into mjData comes from here.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <string>

#include "core/joint_layout.h"
#include "core/sensor_frame.h"

namespace rg {

struct PlatformMap {
  std::array<int, kArmJoints> arm_qpos{}, arm_dof{}, arm_actuator{};
  std::array<int, kFingerJoints> finger_qpos{}, finger_dof{}, finger_actuator{};
  std::array<int, kFingerJoints> finger_joint{};
  // motor angle = R q per finger (rows motors, cols [abd, mcp, pip, dip]); joint torque = R^T tau
  std::array<Eigen::Matrix4d, 2> coupling;
  std::array<Eigen::Matrix4d, 2> coupling_inv_t;  // R^-T: joint torque -> motor torque
  std::array<int, kNumProximity> tof_site{};
  std::array<int, 2> tip_geom{}, tip_site{}, tip_body{};
  int palm_site = -1;
  int gripper_body = -1;  // link 7: every body in its subtree is "the gripper"
};

// Throws ConfigError naming `origin` and the missing element when the model is not the platform.
PlatformMap map_platform(const mjModel* m, const std::string& origin);

extern const std::array<const char*, kArmJoints> kArmJointNames;
extern const std::array<const char*, kFingerJoints> kFingerJointNames;
extern const std::array<const char*, kNumProximity> kTofSiteNames;

}  // namespace rg
