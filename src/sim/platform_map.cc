#include "sim/platform_map.h"

#include <Eigen/LU>

#include "core/error.h"

namespace rg {

const std::array<const char*, kArmJoints> kArmJointNames = {"arm_j1", "arm_j2", "arm_j3", "arm_j4",
                                                            "arm_j5", "arm_j6", "arm_j7"};
const std::array<const char*, kFingerJoints> kFingerJointNames = {
    "l_abd", "l_mcp", "l_pip", "l_dip", "r_abd", "r_mcp", "r_pip", "r_dip"};
const std::array<const char*, kNumProximity> kTofSiteNames = {
    "tof_l_out", "tof_l_fwd", "tof_l_in", "tof_palm", "tof_r_in", "tof_r_fwd", "tof_r_out"};

namespace {

constexpr std::array<const char*, kArmJoints> kArmActuators = {
    "arm_m1", "arm_m2", "arm_m3", "arm_m4", "arm_m5", "arm_m6", "arm_m7"};
constexpr std::array<const char*, kFingerJoints> kFingerActuators = {
    "l_motor_abd", "l_motor_mcp", "l_motor_pip", "l_motor_dip",
    "r_motor_abd", "r_motor_mcp", "r_motor_pip", "r_motor_dip"};

int need(const mjModel* m, int type, const char* name, const std::string& origin,
         const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw ConfigError(origin + ": not a reflexgrasp platform model: " + what + " '" + name +
                      "' is missing (see models/README.md for the required names)");
  }
  return id;
}

}  // namespace

PlatformMap map_platform(const mjModel* m, const std::string& origin) {
  PlatformMap p;
  for (int i = 0; i < kArmJoints; ++i) {
    const int j = need(m, mjOBJ_JOINT, kArmJointNames[i], origin, "joint");
    p.arm_qpos[i] = m->jnt_qposadr[j];
    p.arm_dof[i] = m->jnt_dofadr[j];
    p.arm_actuator[i] = need(m, mjOBJ_ACTUATOR, kArmActuators[i], origin, "actuator");
  }
  for (int i = 0; i < kFingerJoints; ++i) {
    const int j = need(m, mjOBJ_JOINT, kFingerJointNames[i], origin, "joint");
    p.finger_joint[i] = j;
    p.finger_qpos[i] = m->jnt_qposadr[j];
    p.finger_dof[i] = m->jnt_dofadr[j];
    p.finger_actuator[i] = need(m, mjOBJ_ACTUATOR, kFingerActuators[i], origin, "actuator");
  }
  // the coupling matrix is whatever the model's cables say: each finger motor's actuator drives a
  // fixed tendon whose joint coefficients form one row of R.
  for (int f = 0; f < 2; ++f) {
    p.coupling[f].setZero();
    for (int row = 0; row < kFingerJointsPerFinger; ++row) {
      const int a = p.finger_actuator[f * kFingerJointsPerFinger + row];
      if (m->actuator_trntype[a] != mjTRN_TENDON) {
        throw ConfigError(origin + ": actuator " + kFingerActuators[f * 4 + row] +
                          " must drive a cable tendon (models/README.md)");
      }
      const int t = m->actuator_trnid[2 * a];
      for (int w = m->tendon_adr[t]; w < m->tendon_adr[t] + m->tendon_num[t]; ++w) {
        if (m->wrap_type[w] != mjWRAP_JOINT) {
          throw ConfigError(origin + ": cable tendon of " + kFingerActuators[f * 4 + row] +
                            " must be a fixed tendon");
        }
        for (int col = 0; col < kFingerJointsPerFinger; ++col) {
          if (m->wrap_objid[w] == p.finger_joint[f * kFingerJointsPerFinger + col]) {
            p.coupling[f](row, col) += m->wrap_prm[w] * m->actuator_gear[6 * a];
          }
        }
      }
    }
    if (std::abs(p.coupling[f].determinant()) < 1e-9) {
      throw ConfigError(origin + ": the cable coupling matrix of a finger is singular");
    }
    p.coupling_inv_t[f] = p.coupling[f].inverse().transpose();
  }
  for (int i = 0; i < kNumProximity; ++i) {
    p.tof_site[i] = need(m, mjOBJ_SITE, kTofSiteNames[i], origin, "ToF site");
  }
  p.tip_geom = {need(m, mjOBJ_GEOM, "l_tip", origin, "fingertip geom"),
                need(m, mjOBJ_GEOM, "r_tip", origin, "fingertip geom")};
  p.tip_site = {need(m, mjOBJ_SITE, "l_tip_site", origin, "fingertip site"),
                need(m, mjOBJ_SITE, "r_tip_site", origin, "fingertip site")};
  p.tip_body = {m->geom_bodyid[p.tip_geom[0]], m->geom_bodyid[p.tip_geom[1]]};
  p.palm_site = need(m, mjOBJ_SITE, "palm", origin, "site");
  p.gripper_body = m->jnt_bodyid[need(m, mjOBJ_JOINT, "arm_j7", origin, "joint")];
  return p;
}

}  // namespace rg
