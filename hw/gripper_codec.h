#pragma once
// The gripper board's CAN FD frames (the exact layout is in hw/README.md). The board runs the
// finger joint PD of eq. (1) at 500 Hz and maps joint torques to its eight Dynamixels through the
// cable coupling, so both frames are in joint space (left finger first, [abd, MCP, PIP, DIP]).
//
//   command, id 0x20, FD, 64 bytes: 8 joints x (p16 v12 kp12 kd12 t12), the MIT motor layout
//   special, id 0x20, 8 bytes:      FF x7 FC enable (torque on), FF x7 FD disable
//   state,   id 0x21, FD, 64 bytes: [0] sequence [1] flags, [2..41] 8 joints x (p16 v12 tau12),
//                                   [42..56] per tip fx fy fz theta phi at 12 bits,
//                                   [57..63] ToF [mm] in eq. (2) order, 255 = no reading
//
// The board answers every command and special frame with one state frame.

#include <array>
#include <cstdint>

#include "core/joint_command.h"
#include "core/robot_state.h"
#include "core/sensor_frame.h"
#include "hw/can_frame.h"
#include "hw/decode_stats.h"
#include "hw/quantize.h"

namespace rg::hw {

struct GripperRanges {
  // command fields, every joint alike
  Range p{-3.2, 3.2};    // [rad]
  Range v{-20.0, 20.0};  // [rad/s]
  Range kp{0.0, 20.0};   // [N m/rad]
  Range kd{0.0, 1.0};    // [N m s/rad]
  Range t{-8.0, 8.0};    // [N m] joint torque (feed-forward; state: measured)
  // fingertip sensor: force in the contact frame, location on the sphere
  // 4096 codes with zero on code 2048, so that "no force" and the nominal contact read exactly 0
  Range force{-40.96, 40.94};                                      // [N] fx, fy, fz (0.02 N)
  Range theta{-3.14159265358979, 3.14159265358979 * 2047 / 2048};  // [rad]
  Range phi{-1.5707963267949, 1.5707963267949 * 2047 / 2048};      // [rad]
  int tof_max_mm = 200;  // codes 0..tof_max_mm are readings; 255 is "no reading"
};

inline constexpr std::uint8_t kTofNoReading = 255;

using GripperCommand = std::array<JointTarget, kFingerJoints>;

struct GripperState {
  std::uint8_t sequence = 0;  // increments with every state frame the board sends
  bool enabled = false;       // torque on (between enable and disable)
  std::array<double, kFingerJoints> q{}, qd{}, tau{};  // [rad], [rad/s], [N m]
  std::array<FingertipContact, 2> tip{};
  std::array<bool, 2> tip_valid{};
  // [m]; a code of 255 decodes to max range with valid false (as the sim reports a miss)
  std::array<double, kNumProximity> proximity{};
  std::array<bool, kNumProximity> proximity_valid{};
};

// What the board reports for the fingers' state and the latest sensor sample, and back.
GripperState gripper_state_of(const RobotState& state, const SensorFrame& sensors, bool enabled);
void apply_gripper_state(const GripperState& s, RobotState& state, SensorFrame& sensors);

enum class GripperFrameKind { kCommand, kEnable, kDisable };

CanFrame encode_gripper_command(std::uint32_t id, const GripperCommand& c, const GripperRanges& r);
CanFrame encode_gripper_special(std::uint32_t id, GripperFrameKind kind);  // not kCommand
CanFrame encode_gripper_state(std::uint32_t id, const GripperState& s, const GripperRanges& r);

// The board's side.
DecodeResult decode_gripper_frame(const CanFrame& f, std::uint32_t id, const GripperRanges& r,
                                  GripperFrameKind& kind, GripperCommand& out, DecodeStats& stats);
// The controller's side.
DecodeResult decode_gripper_state(const CanFrame& f, std::uint32_t id, const GripperRanges& r,
                                  GripperState& out, DecodeStats& stats);

}  // namespace rg::hw
