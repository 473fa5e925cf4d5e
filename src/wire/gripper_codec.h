#pragma once
// The gripper board's CAN FD frames as github.com/saloutos/MIT-ICL_DXL_Board defines them in its
// 9-Dynamixel, with-sensors version (2023-11, commit eb563df; Core/Src/pack_can_functions.cpp,
// Core/Src/dxl_control.cpp, Core/Inc/fdcan.h). Layout in hw/README.md. The board runs each
// joint's PD (eq. (1)) itself and maps joint torques to the Dynamixels through the cable coupling.
//
//   mode,          id 80: byte 7 FC current control (the joint PD), FD position control
//   left command,  id 3, FD: board joints 0..3 (MCP, PIP, DIP, abd), 8 bytes each, MIT layout
//   right command, id 4, FD: board joints 4..8 (right MCP, PIP, DIP, abd, wrist roll)
//   joint state,   id 1, FD 48 bytes: 9 x (p16 v12 t12): L MCP PIP DIP, R MCP PIP DIP, L abd,
//                  R abd, wrist
//   sensors,       id 2, FD 48 bytes: per tip fx fy fz theta phi (12 bits), 5 raw ToF bytes per
//                  finger, the palm ToF byte, then the palm FSRs and the four phalanx sensors
//
// The board sends both state frames on its own timer (TIM3, about 199 Hz), not in answer to a
// command, as FD frames without bit-rate switch. Gains and torques travel multiplied by the
// board's scales (KP_SCALE, KD_SCALE, T_SCALE = 50).

#include <array>
#include <cstdint>

#include "core/joint_command.h"
#include "core/robot_state.h"
#include "core/sensor_frame.h"
#include "wire/can_frame.h"
#include "wire/decode_stats.h"
#include "wire/quantize.h"

namespace rg::hw {

struct GripperRanges {
  // joint fields in joint units (fdcan.h's limits divided by the scale)
  Range p{-12.5, 12.5};  // [rad] P_MIN..P_MAX
  Range v{-65.0, 65.0};  // [rad/s] V_MIN..V_MAX
  Range kp{0.0, 10.0};   // [N m/rad] KP 0..500 / KP_SCALE
  Range kd{0.0, 0.2};    // [N m s/rad] KD 0..10 / KD_SCALE
  Range t{-1.44, 1.44};  // [N m] T -72..72 / T_SCALE (command and measured)
  double scale = 50.0;   // KP_SCALE = KD_SCALE = T_SCALE
  // fingertip sensor (pack_reply48_sens)
  Range force_t{-20.0, 20.0};  // [N] fx, fy (FT_MIN..FT_MAX)
  Range force_n{-30.0, 30.0};  // [N] fz (FN_MIN..FN_MAX)
  Range angle{-135.0, 45.0};   // [deg] theta, phi (ANG_MIN..ANG_MAX)
  int tof_max_mm = 200;        // our ToF max range; codes above read as no reading
};

inline constexpr int kBoardJoints = 9;  // 8 finger joints + the wrist roll
inline constexpr int kBoardFrameBytes = 48;
inline constexpr std::uint8_t kTofNoReading = 0;     // the sensor's "no reading"
inline constexpr std::uint8_t kTofOutOfRange = 255;  // nothing within range (the group's sim)

using GripperCommand = std::array<JointTarget, kFingerJoints>;

struct BoardIds {
  std::uint32_t mode = 80, left_command = 3, right_command = 4, joint_state = 1, sensors = 2;
};

// The two state frames, decoded, in our joint order (left first, [abd, MCP, PIP, DIP]).
struct GripperJoints {
  std::array<double, kFingerJoints> q{}, qd{}, tau{};  // [rad], [rad/s], [N m]
  double wrist_q = 0.0, wrist_qd = 0.0, wrist_tau = 0.0;
};
struct GripperSensors {
  // per tip: force [N] in the contact frame, theta, phi [rad] (sent in degrees)
  std::array<FingertipContact, 2> tip{};
  std::array<std::array<std::uint8_t, 5>, 2> tof{};  // raw [mm]: fwd, in, fwd, in, out
  std::uint8_t palm_tof = 0;                         // raw [mm]
  // bytes 27..45 (pack_reply48_sens): per sensor a ToF byte and two 12-bit FSRs; the palm's ToF
  // is byte 26 (palm_tof), so its FSRs are bytes 27..29, then phalanx 1..4 four bytes each
  std::array<std::uint16_t, 2> palm_fsr{};
  std::array<std::uint8_t, 4> phalanx_tof{};
  std::array<std::array<std::uint16_t, 2>, 4> phalanx_fsr{};
};

enum class BoardMode : std::uint8_t { kCurrentControl = 0xFC, kPositionControl = 0xFD };

CanFrame encode_board_mode(const BoardIds& ids, BoardMode mode);
// The left (id 3) and right (id 4) command frames; the wrist slot gets `wrist`.
std::array<CanFrame, 2> encode_gripper_command(const BoardIds& ids, const GripperCommand& c,
                                               const JointTarget& wrist, const GripperRanges& r);
CanFrame encode_gripper_joints(const BoardIds& ids, const GripperJoints& s, const GripperRanges& r);
CanFrame encode_gripper_sensors(const BoardIds& ids, const GripperSensors& s,
                                const GripperRanges& r);

// The board's side: a mode frame or one command frame (updating its finger's slots of `out`).
enum class BoardFrameKind { kMode, kLeftCommand, kRightCommand };
DecodeResult decode_board_frame(const CanFrame& f, const BoardIds& ids, const GripperRanges& r,
                                BoardFrameKind& kind, BoardMode& mode, GripperCommand& out,
                                JointTarget& wrist, DecodeStats& stats);
// The controller's side.
DecodeResult decode_gripper_joints(const CanFrame& f, const BoardIds& ids, const GripperRanges& r,
                                   GripperJoints& out, DecodeStats& stats);
DecodeResult decode_gripper_sensors(const CanFrame& f, const BoardIds& ids, const GripperRanges& r,
                                    GripperSensors& out, DecodeStats& stats);

// Raw sensors -> SensorFrame: ToF to eq. (2)'s channels as the group's potential-field demo
// reads them (forward = mean of raw 0 and 2 when both are readings, inward = raw 1 and 3,
// outward = raw 4); contact = fz above `contact_force` (the board sends no flag).
void apply_gripper_sensors(const GripperSensors& s, const GripperRanges& r, double contact_force,
                           SensorFrame& out);
// SensorFrame -> raw, for the emulator: each pair carries the channel twice, a miss is 255.
GripperSensors gripper_sensors_of(const SensorFrame& f);

}  // namespace rg::hw
