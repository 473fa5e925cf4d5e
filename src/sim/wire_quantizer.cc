#include "sim/wire_quantizer.h"

#include "core/error.h"
#include "hw/gripper_codec.h"
#include "hw/mit_motor_codec.h"

namespace rg {

WireQuantizer::WireQuantizer(const Scenario& scenario)
    : config_(hw::default_can_config(scenario)) {}

JointCommand WireQuantizer::command(const JointCommand& c) const {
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
  const hw::CanFrame f = hw::encode_gripper_command(gc.command_id, g, gc.ranges);
  hw::GripperFrameKind kind;
  RG_CHECK(hw::decode_gripper_frame(f, gc.command_id, gc.ranges, kind, g, stats) ==
                   hw::DecodeResult::kOk &&
               kind == hw::GripperFrameKind::kCommand,
           "wire round trip: gripper command not decodable");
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
  const hw::GripperState s = hw::gripper_state_of(state, sensors, true);
  const hw::GripperConfig& gc = config_.gripper;
  const hw::CanFrame f = hw::encode_gripper_state(gc.state_id, s, gc.ranges);
  hw::GripperState got;
  RG_CHECK(hw::decode_gripper_state(f, gc.state_id, gc.ranges, got, stats) == hw::DecodeResult::kOk,
           "wire round trip: gripper state not decodable");
  hw::apply_gripper_state(got, state, sensors);
}

}  // namespace rg
