#pragma once
// Kinematic and inertial parameters of the platform, as the controller knows them.
//
// The controller never reads the MJCF; it carries its own model of the robot, as it would on the
// real hardware. models/platform.xml is written to the same numbers, and
// test/sim/kinematics_vs_model_test.cc checks the two agree (FK against MuJoCo's site poses).
// Lengths in metres, masses in kg, angles in radians.

#include <array>

#include "core/joint_layout.h"

namespace rg {

struct ArmGeometry {
  // shoulder centre (the intersection of joints 1-3) in the world frame.
  std::array<double, 3> shoulder_world = {0.0, 0.0, 0.95};
  double upper_arm = 0.30;       // shoulder centre -> elbow axis, along link 3 x
  double forearm = 0.30;         // elbow axis -> wrist centre, along link 4 x
  double wrist_to_palm = 0.097;  // wrist centre -> palm origin (gripper frame), along link 7 x

  // joint limits [rad], joint i in order j1..j7.
  std::array<double, kArmJoints> q_min = {-2.9, -1.75, -2.9, -0.1, -1.9, -1.5, -2.9};
  std::array<double, kArmJoints> q_max = {2.9, 1.75, 2.9, 2.6, 1.9, 1.5, 2.9};
  // torque limits [N m] of the proprioceptive actuators (j1-j6) and the XM540 wrist roll (j7).
  std::array<double, kArmJoints> tau_max = {36.0, 36.0, 24.0, 24.0, 8.0, 8.0, 8.0};
  std::array<double, kArmJoints> qd_max = {10.0, 10.0, 12.0, 12.0, 15.0, 15.0, 8.0};

  // link masses and centres of mass in the link's own frame; link i moves with joint i.
  // link 7 lumps the gripper (wrist roll actuator, palm, both fingers at rest): 1.2 kg.
  std::array<double, kArmJoints> link_mass = {0.6, 0.4, 1.0, 0.6, 0.2, 0.2, 1.2};
  std::array<std::array<double, 3>, kArmJoints> link_com = {{{0.0, 0.0, 0.0},
                                                             {0.0, 0.0, 0.0},
                                                             {0.15, 0.0, 0.0},
                                                             {0.15, 0.0, 0.0},
                                                             {0.0, 0.0, 0.0},
                                                             {0.0, 0.0, 0.0},
                                                             {0.085, 0.0, 0.0}}};
};

struct FingerGeometry {
  // finger bases (abduction axes) in the gripper frame: left at +y, right at -y.
  double base_x = 0.0;
  double base_half_spacing = 0.0565;  // bases 113 mm apart
  double abd_to_mcp = 0.0185;
  double proximal = 0.050;  // MCP -> PIP
  double middle = 0.040;    // PIP -> DIP
  double distal = 0.0325;   // DIP -> fingertip sphere centre
  double tip_radius = 0.010;
  // the forward ToF on the distal link (hand.xml's l_dip_tof1/3): this far along the link from
  // DIP and this far to the finger's outer side, looking along the link
  double fwd_tof_along = 0.035;
  double fwd_tof_out = 0.008;

  // joint limits [rad] in the closing-positive convention (both fingers alike): the group's
  // public hand model (saloutos/brl_gripper, hand.xml): abduction (mcr) +-1, MCP, PIP and DIP
  // +-pi/2
  std::array<double, kFingerJointsPerFinger> q_min = {-1.0, -1.5708, -1.5708, -1.5708};
  std::array<double, kFingerJointsPerFinger> q_max = {1.0, 1.5708, 1.5708, 1.5708};
  // XM430-W350 stall torque at 12 V [N m], per motor.
  double motor_tau_max = 4.1;
  double qd_max = 8.0;
};

// The palm between the finger bases (gripper frame, origin on the abduction axes' line).
struct PalmGeometry {
  // palm ToF origin ahead of the abduction axes, on the palm sensor block's face: the group's
  // public hand model has palm_tof at x = 0.118 m and the finger bases at x = 0.097 m
  double tof_x = 0.021;
};

struct PlatformGeometry {
  ArmGeometry arm;
  FingerGeometry finger;
  PalmGeometry palm;
};

}  // namespace rg
