#pragma once
// How many joints the platform has and in which order the boundary types store them. Every layer
// sizes its arrays from here; the geometry (lengths, limits, masses) is the controller's
// (control/platform_geometry.h).

namespace rg {

inline constexpr int kArmJoints = 7;
inline constexpr int kFingerJointsPerFinger = 4;
inline constexpr int kFingerJoints = 2 * kFingerJointsPerFinger;  // left finger first

// Finger index and the joints of one finger, in the order of RobotState::finger_q.
enum Finger : int { kLeft = 0, kRight = 1 };
enum FingerJoint : int { kAbd = 0, kMcp = 1, kPip = 2, kDip = 3 };

}  // namespace rg
