// The CAN backend end to end over UDP against the emulator (hardware-in-the-loop style): the
// lifecycle on the wire, and the state that comes back equals the simulation's within the wire's
// quantization.

#include "hw/can_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "support/emulated_robot.h"

namespace rg::hw {
namespace {

using testing::EmulatedRobot;
using testing::HoldAndClose;

TEST(CanBackend, ConfigureNamesTheDeviceThatDoesNotAnswer) {
  Scenario s;
  CanConfig config = testing::test_config(s);
  config.answer_timeout = 0.05;
  EmulatedRobot robot(config, s);
  robot.emulator().set_muted(5, true);
  try {
    robot.backend().configure();
    FAIL() << "configure() should have thrown";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("motor j6 (CAN id 6) did not answer"), std::string::npos)
        << e.what();
  }
}

TEST(CanBackend, ActivateEntersMotorModeInOrderAndDeactivateDampsThenExits) {
  Scenario s;
  EmulatedRobot robot(testing::test_config(s), s);
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  EXPECT_TRUE(b.active());
  robot.stop();
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_TRUE(robot.emulator().drive(i).enabled) << i;
    EXPECT_EQ(robot.emulator().drive(i).enters, 1) << i;
  }
  EXPECT_TRUE(robot.emulator().board().enabled);
  robot.start();
  b.deactivate();
  b.deactivate();  // idempotent
  robot.stop();
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_FALSE(robot.emulator().drive(i).enabled) << i;
    EXPECT_TRUE(robot.emulator().drive(i).damped_before_exit) << i;
  }
  // eb563df has no disable: the board is left in current control with an all-zero (limp)
  // command, after damping
  EXPECT_EQ(robot.emulator().board().disables, 1);
  EXPECT_TRUE(robot.emulator().board().damped_before_disable);
  EXPECT_TRUE(b.fault().empty()) << b.fault();
}

TEST(CanBackend, HoldAndCloseOverUdpMatchesTheSimulationWithinQuantization) {
  Scenario s;
  const CanConfig config = testing::test_config(s);
  // what travels over the wire is checked, not the machine's speed: lockstep on one clock
  rg::testing::SimClock clock;
  EmulatedRobot robot(config, s, {}, testing::Buses::kOne, &clock);
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  HoldAndClose controller(s, 0.1, 0.6);
  RobotState state, first;
  SensorFrame sensors;
  const int cycles = static_cast<int>(0.6 * config.loop_hz);
  for (int k = 0; k < cycles; ++k) {
    ASSERT_EQ(robot.read(state, sensors), Status::kOk) << b.fault();
    if (k == 0) first = state;
    ASSERT_EQ(b.write(controller.update(state, sensors, Goal{})), Status::kOk) << b.fault();
  }
  // the emulator answers what is pending and stops; the next read collects those replies
  robot.stop();
  ASSERT_EQ(robot.read(state, sensors), Status::kOk) << b.fault();
  const Emulator& e = robot.emulator();
  // the drives and the board pack in float (no clamp, truncated): a value lands at most one code
  // below the truth, or a float rounding of the range above it
  auto tol = [](Range r, int bits) {
    return quantum(r, bits) + 1e-6 * std::max(std::abs(r.min), std::abs(r.max));
  };
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config.motors[i];
    const JointReading& truth = e.drive(i).replied;
    const double tr = std::abs(m.transmission);
    EXPECT_NEAR(state.arm_q[i], truth.q, tol(m.ranges.p, 16) / tr) << i;
    EXPECT_NEAR(state.arm_qd[i], truth.qd, tol(m.ranges.v, 12) / tr) << i;
    // the lab's 08bfade drives measure no torque for the reply: what they send is the largest i_q
    // since the last command (MotorReply), which never reaches RobotState
    EXPECT_TRUE(std::isnan(state.arm_tau[i])) << i;
    EXPECT_NEAR(b.drive_reply(i).peak_torque * m.direction * m.transmission, truth.tau_peak,
                tol(m.ranges.t_reply, 12) * tr)
        << i;
    EXPECT_NEAR(b.drive_reply(i).voltage_margin, truth.voltage_margin, 40.0 / 255) << i;
    EXPECT_GT(truth.voltage_margin, 13.0) << i;  // in motor mode on 24 V
    // the hold holds: gravity feed-forward, stiff gains
    EXPECT_NEAR(state.arm_q[i], first.arm_q[i], 0.05) << i;
  }
  const GripperJoints& g = e.board().replied;
  const GripperRanges& r = config.gripper.ranges;
  for (int i = 0; i < kFingerJoints; ++i) {
    EXPECT_NEAR(state.finger_q[i], g.q[i], tol(r.p, 16)) << i;
    EXPECT_NEAR(state.finger_qd[i], g.qd[i], tol(r.v, 12)) << i;
    EXPECT_NEAR(state.finger_tau[i], g.tau[i], tol(r.t, 12)) << i;
  }
  // the sensors: forces and angles within a code (angles travel in degrees), the ToF bytes and
  // so the proximity channels exactly as the board sent them
  const GripperSensors& raw = e.board().replied_sensors;
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  SensorFrame want;
  apply_gripper_sensors(raw, r, config.gripper.contact_force, want);
  for (int t = 0; t < 2; ++t) {
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(sensors.tip[t].force[c], raw.tip[t].force[c], tol(r.force_t, 12));
    }
    EXPECT_NEAR(sensors.tip[t].force[2], raw.tip[t].force[2], tol(r.force_n, 12));
    EXPECT_NEAR(sensors.tip[t].theta, raw.tip[t].theta, tol(r.angle, 12) * kDeg);
    EXPECT_NEAR(sensors.tip[t].phi, raw.tip[t].phi, tol(r.angle, 12) * kDeg);
    EXPECT_TRUE(sensors.tip_valid[t]);
  }
  for (int i = 0; i < kNumProximity; ++i) {
    EXPECT_EQ(sensors.proximity[i], want.proximity[i]) << i;
    EXPECT_EQ(sensors.proximity_valid[i], want.proximity_valid[i]) << i;
  }
  // the hand closed towards its target (cable-driven flexion, soft gains)
  for (int f = 0; f < 2; ++f) {
    EXPECT_GT(state.finger_q[f * kFingerJointsPerFinger + kMcp], 0.3) << f;
  }
  EXPECT_EQ(b.decode_stats().rejected(), 0u);
  EXPECT_EQ(b.transport().stats().rejected, 0u);
  EXPECT_GE(b.loop_stats().cycles(), static_cast<std::uint64_t>(cycles - 1));
  robot.start();
  b.deactivate();
  EXPECT_NE(b.report().find("stop: deactivated"), std::string::npos) << b.report();
}

TEST(CanBackend, EveryClampedFieldIsCountedByKindAndReported) {
  Scenario s;
  EmulatedRobot robot(testing::test_config(s), s);
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  HoldAndClose controller(s, 10.0);
  RobotState state;
  SensorFrame sensors;
  for (int tick = 0; tick < 3; ++tick) {
    ASSERT_EQ(robot.read(state, sensors), Status::kOk) << b.fault();
    JointCommand c = controller.update(state, sensors, Goal{});
    // the closing reflex's feed-forward on both MCPs, past the board's +-1.44 N m field
    c.finger[kLeft * kFingerJointsPerFinger + kMcp].tau_ff = 2.8;
    c.finger[kRight * kFingerJointsPerFinger + kMcp].tau_ff = -2.8;
    ASSERT_EQ(b.write(c), Status::kOk) << b.fault();
  }
  b.deactivate();
  EXPECT_EQ(b.clamped_by_kind()[ClampKind::kFingerTorque], 2u * 3u);
  EXPECT_NE(b.report().find("finger_tau 6"), std::string::npos) << b.report();
}

}  // namespace
}  // namespace rg::hw

namespace rg::hw {
namespace {

using testing::Buses;
using testing::EmulatedRobot;
using testing::HoldAndClose;

TEST(CanBackend, WithTwoBusesAFrameOnTheOtherBusIsCountedAndNeverUsed) {
  Scenario s;
  const CanConfig config = testing::test_config(s);
  EmulatedRobot robot(config, s, {}, Buses::kTwo);
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  HoldAndClose controller(s, 10.0);
  RobotState before, after;
  SensorFrame sensors;
  ASSERT_EQ(robot.read(before, sensors), Status::kOk) << b.fault();
  ASSERT_EQ(b.write(controller.update(before, sensors, Goal{})), Status::kOk) << b.fault();
  robot.stop();  // the emulator answers what is pending; its sockets are the test's now
  // the board's joint state on the drives' bus and a reply of drive j1 on the board's, with
  // values neither device has: every finger at -2 rad, j1 at -10 rad
  GripperJoints fake;
  fake.q.fill(-2.0);
  ASSERT_EQ(robot.robot_arm_bus().send(
                encode_gripper_joints(config.gripper.ids, fake, config.gripper.ranges)),
            Status::kOk);
  const MotorReply reply = joint_to_reply({-10.0, 0.0, 0.0}, config.motors[0]);
  ASSERT_EQ(robot.robot_board_bus().send(
                encode_motor_reply(config.master_id, reply, config.motors[0].ranges)),
            Status::kOk);
  ASSERT_EQ(robot.read(after, sensors), Status::kOk) << b.fault();
  EXPECT_EQ(b.wrong_bus_frames(), 2u) << b.report();
  EXPECT_NEAR(after.arm_q[0], before.arm_q[0], 0.05);
  for (int i = 0; i < kFingerJoints; ++i) EXPECT_GT(after.finger_q[i], -1.0) << i;
  EXPECT_EQ(b.decode_stats().rejected(), 0u);
  const std::string report = b.report();
  EXPECT_NE(report.find("2 on the wrong bus, dropped (last: drive reply frame (id 0, CAN 2.0) on "
                        "the board bus udp:127.0.0.1:" +
                        std::to_string(robot.robot_board_bus().local_port())),
            std::string::npos)
      << report;
  robot.start();
  b.deactivate();
  EXPECT_TRUE(b.fault().empty()) << b.fault();
}

TEST(CanBackend, WithTwoBusesTheEmulatorObeysEachDeviceOnItsOwnBusOnly) {
  Scenario s;
  const CanConfig config = testing::test_config(s);
  UdpTransport arm("127.0.0.1", 0, UdpTransport::Role::kBind);
  UdpTransport board("127.0.0.1", 0, UdpTransport::Role::kBind);
  Emulator e(s, config, arm, board);
  UdpTransport to_arm("127.0.0.1", arm.local_port(), UdpTransport::Role::kConnect);
  UdpTransport to_board("127.0.0.1", board.local_port(), UdpTransport::Role::kConnect);
  const BoardIds& ids = config.gripper.ids;
  // drive j1's enter-motor-mode on the board's bus, the board's mode frame on the drives'
  to_board.send(encode_motor_special(1, MotorFrameKind::kEnter));
  to_arm.send(encode_board_mode(ids, BoardMode::kCurrentControl));
  ASSERT_EQ(e.serve([] { return false; }, 0.05), Status::kOk) << e.fault();
  EXPECT_EQ(e.wrong_bus_frames(), 2u) << e.summary();
  EXPECT_FALSE(e.drive(0).enabled);
  EXPECT_FALSE(e.board().enabled);
  // each on its own bus: obeyed, and answered there
  to_arm.send(encode_motor_special(1, MotorFrameKind::kEnter));
  to_board.send(encode_board_mode(ids, BoardMode::kCurrentControl));
  // until the board has started up and sent its state (eb563df: after the mode frame)
  ASSERT_EQ(e.serve([&] { return e.board().state_frames > 0; }, 10.0), Status::kOk) << e.fault();
  EXPECT_EQ(e.wrong_bus_frames(), 2u) << e.summary();
  EXPECT_TRUE(e.drive(0).enabled);
  EXPECT_TRUE(e.board().enabled);
  RxFrame rx;
  int arm_replies = 0, arm_board_frames = 0, board_states = 0, board_drive_frames = 0;
  while (to_arm.receive(rx) == RxResult::kFrame) {
    arm_replies += rx.frame.id == config.master_id;
    arm_board_frames += rx.frame.id == ids.joint_state || rx.frame.id == ids.sensors;
  }
  while (to_board.receive(rx) == RxResult::kFrame) {
    board_states += rx.frame.id == ids.joint_state;
    board_drive_frames += rx.frame.id == config.master_id;
  }
  EXPECT_EQ(arm_replies, 1);  // j1 answers the frame it obeyed, not the one it ignored
  EXPECT_EQ(arm_board_frames, 0);
  EXPECT_GT(board_states, 0);  // the board's timer, once it knows where to send
  EXPECT_EQ(board_drive_frames, 0);
}

}  // namespace
}  // namespace rg::hw
