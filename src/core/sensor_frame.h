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

// What the gripper board sends beyond eq. (2)'s sensors (eb563df's sensor frame, bytes 27..45):
// raw readings, logged and shown by hw-check, not used by the controller. -1: not sent.
struct SensorExtras {
  bool present = false;                 // decoded from a board's frame (never in simulation)
  std::array<int, 2> palm_fsr{-1, -1};  // raw 12-bit FSR counts, palm FSR 1 and 2
  // eb563df's phalanx-1 handler writes the palm's FSR slots (hw/README.md): the palm FSRs may
  // be phalanx 1's, and phalanx 1's own FSRs are never sent (-1)
  bool palm_fsr_may_be_phalanx1 = false;
  std::array<int, 4> phalanx_tof{-1, -1, -1, -1};  // [mm] raw byte per phalanx 1..4 (0: none)
  std::array<std::array<int, 2>, 4> phalanx_fsr{{{-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}}};
};

struct SensorFrame {
  double timestamp = 0.0;  // [s] when the sample was taken (older than RobotState::time by the
                           // sensor latency and sample-and-hold)
  // ToF distances [m] along each ray from its emitter; a miss or invalid reading is max range.
  std::array<double, kNumProximity> proximity{};
  std::array<bool, kNumProximity> proximity_valid{};
  std::array<FingertipContact, 2> tip{};  // [left, right]
  std::array<bool, 2> tip_valid{};
  SensorExtras extras;
};

}  // namespace rg
