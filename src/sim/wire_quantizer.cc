#include "sim/wire_quantizer.h"

#include "core/error.h"
#include "wire/gripper_codec.h"
#include "wire/mit_motor_codec.h"

namespace rg {

WireQuantizer::WireQuantizer(const Scenario& scenario)
    : config_(hw::default_can_config(scenario.hw, scenario.rates.controller_hz,
                                     scenario.sensors.contact_force_floor)) {
  hw::check_can_config(config_);  // the drives' layouts and ranges are the configured ones
}

JointCommand WireQuantizer::command(const JointCommand& c, hw::ClampCounts* clamps) const {
  // nothing is clamped unseen: what the encoders below saturate is counted first
  if (clamps != nullptr) *clamps += hw::count_wire_clamps(c, config_);
  JointCommand out = c;
  hw::DecodeStats stats;
  for (int i = 0; i < kArmJoints; ++i) {
    const hw::MotorConfig& m = config_.motors[i];
    const hw::CanFrame f =
        hw::encode_motor_command(m.id, hw::joint_to_motor(c.arm[i], m), m.ranges);
    hw::MotorFrameKind kind;
    hw::MotorCommand mc;
    RG_CHECK(hw::decode_motor_frame(f, m.id, m.ranges, kind, mc, stats) == hw::DecodeResult::kOk &&
                 kind == hw::MotorFrameKind::kCommand,
             "wire round trip: arm command not decodable");
    out.arm[i] = hw::motor_to_joint(mc, m);
  }
  hw::GripperCommand g;
  for (int i = 0; i < kFingerJoints; ++i) g[i] = c.finger[i];
  const hw::GripperConfig& gc = config_.gripper;
  JointTarget wrist;
  for (const hw::CanFrame& f : hw::encode_gripper_command(gc.ids, g, wrist, gc.ranges)) {
    hw::BoardFrameKind kind;
    hw::BoardMode mode;
    RG_CHECK(hw::decode_board_frame(f, gc.ids, gc.ranges, kind, mode, g, wrist, stats) ==
                 hw::DecodeResult::kOk,
             "wire round trip: gripper command not decodable");
  }
  for (int i = 0; i < kFingerJoints; ++i) out.finger[i] = g[i];
  return out;
}

void WireQuantizer::state(RobotState& state, SensorFrame& sensors) const {
  hw::DecodeStats stats;
  for (int i = 0; i < kArmJoints; ++i) {
    const hw::MotorConfig& m = config_.motors[i];
    const hw::MotorReply sent =
        hw::joint_to_reply({state.arm_q[i], state.arm_qd[i], state.arm_tau[i]}, m);
    const hw::CanFrame f = hw::encode_motor_reply(config_.master_id, sent, m.ranges);
    hw::MotorReply got;
    RG_CHECK(hw::decode_motor_reply(f, config_.master_id, static_cast<int>(m.id), m.ranges, got,
                                    stats) == hw::DecodeResult::kOk,
             "wire round trip: arm reply not decodable");
    const hw::JointReading j = hw::reply_to_joint(got, m);
    state.arm_q[i] = j.q;
    state.arm_qd[i] = j.qd;
    state.arm_tau[i] = j.tau;
  }
  const hw::GripperConfig& gc = config_.gripper;
  hw::GripperJoints joints;
  joints.q = state.finger_q;
  joints.qd = state.finger_qd;
  joints.tau = state.finger_tau;
  RG_CHECK(hw::decode_gripper_joints(hw::encode_gripper_joints(gc.ids, joints, gc.ranges), gc.ids,
                                     gc.ranges, joints, stats) == hw::DecodeResult::kOk,
           "wire round trip: gripper joint state not decodable");
  state.finger_q = joints.q;
  state.finger_qd = joints.qd;
  state.finger_tau = joints.tau;
  hw::GripperSensors raw;
  RG_CHECK(hw::decode_gripper_sensors(
               hw::encode_gripper_sensors(gc.ids, hw::gripper_sensors_of(sensors), gc.ranges),
               gc.ids, gc.ranges, raw, stats) == hw::DecodeResult::kOk,
           "wire round trip: gripper sensors not decodable");
  hw::apply_gripper_sensors(raw, gc.ranges, gc.contact_force, sensors);
}

}  // namespace rg
