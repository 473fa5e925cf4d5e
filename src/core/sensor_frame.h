#pragma once
// One sample of the gripper's exteroceptive sensors (ToF proximity and fingertip contact).

#include <array>

namespace rg {

// Proximity channels in the order of eq. (2) of the paper.
enum ProximityChannel : int {
  kOutL = 0,
  kFwdL = 1,
  kInL = 2,
  kPalm = 3,
  kInR = 4,
  kFwdR = 5,
  kOutR = 6,
  kNumProximity = 7,
};

struct FingertipContact {
  // Force the fingertip applies to what it touches [N], in the fingertip contact frame: z along
  // the outward surface normal at the contact point (so pressing reads fz > 0), x along
  // increasing theta, y along increasing phi. Zero when there is no contact.
  std::array<double, 3> force{};
  // Contact location on the spherical tip [rad] (models/README.md): theta rotates from the
  // inward normal towards the finger's forward axis, phi out of the finger's plane.
  double theta = 0.0;
  double phi = 0.0;
  bool in_contact = false;  // the sensor's own contact flag (normal force above its floor)
};

struct SensorFrame {
  double timestamp = 0.0;  // [s] when the sample was taken (older than RobotState::time by the
                           // sensor latency and sample-and-hold)
  // ToF distances [m] along each ray from its emitter; a miss or invalid reading is max range.
  std::array<double, kNumProximity> proximity{};
  std::array<bool, kNumProximity> proximity_valid{};
  std::array<FingertipContact, 2> tip{};  // [left, right]
  std::array<bool, 2> tip_valid{};
};

}  // namespace rg
