#include "control/joint_limits.h"

#include <algorithm>

namespace rg {

void clamp_to_joint_limits(const PlatformGeometry& geometry, JointCommand& cmd) {
  for (int i = 0; i < kArmJoints; ++i) {
    cmd.arm[i].q_des = std::clamp(cmd.arm[i].q_des, geometry.arm.q_min[i], geometry.arm.q_max[i]);
  }
  for (int i = 0; i < kFingerJoints; ++i) {
    const int j = i % kFingerJointsPerFinger;
    cmd.finger[i].q_des =
        std::clamp(cmd.finger[i].q_des, geometry.finger.q_min[j], geometry.finger.q_max[j]);
  }
}

}  // namespace rg
