#pragma once
// Joint torques that hold the arm against gravity (pure, allocation-free).
//
// tau_g(q) = dV/dq, V = sum_i m_i g z(c_i): the torque [N m] the joints must apply so that the arm
// stays still, i.e. the feed-forward tau_ff of eq. (1). Link masses and centres of mass come from
// ArmGeometry (link_com in each link's own frame; link i moves with joint i; link 7 lumps the
// gripper). An optional payload (a grasped object) is a point mass fixed to the gripper frame.
// World z up; gravity acts along -z.

#include "control/arm_kinematics.h"
#include "control/platform_geometry.h"

namespace rg {

inline constexpr double kGravityAcceleration = 9.81;  // [m/s^2]

struct ArmPayload {
  double mass = 0.0;                                      // [kg]
  Eigen::Vector3d com_gripper = Eigen::Vector3d::Zero();  // [m], gripper frame (palm origin)
};

// centre of mass of link i [m], world frame.
Eigen::Vector3d link_com_world(const ArmGeometry& arm, const ArmFrames& frames, int link);

// gravity-holding joint torques [N m], j1..j7.
ArmVector gravity_torques(const ArmGeometry& arm, const ArmFrames& frames,
                          const ArmPayload& payload = {}, double g = kGravityAcceleration);
ArmVector gravity_torques(const ArmGeometry& arm, const ArmVector& q,
                          const ArmPayload& payload = {}, double g = kGravityAcceleration);

// potential energy [J] of the arm (and payload) relative to world z = 0.
double arm_potential_energy(const ArmGeometry& arm, const ArmVector& q,
                            const ArmPayload& payload = {}, double g = kGravityAcceleration);

}  // namespace rg
