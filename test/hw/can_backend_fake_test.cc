// CanBackend against fake devices on an in-memory bus (test/support/fake_transport.h): the
// lifecycle, the loop, the reply matching and the watchdog, with no UDP and no simulation.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/control_loop.h"
#include "core/error.h"
#include "hw/can_backend.h"
#include "support/fake_transport.h"
#include "support/lab_drives.h"
#include "support/sim_clock.h"
#include "support/temp_dir.h"

namespace rg::hw {
namespace {

using testing::FakeTransport;

// Seven drives that answer every frame to them with a fixed position, and a board that answers
// every frame to it with its state; each can be muted, and a drive can answer as another.
class FakeRobot {
 public:
  explicit FakeRobot(const CanConfig& config) : config_(config) {
    const ArmGeometry arm = PlatformGeometry{}.arm;
    for (int i = 0; i < kArmJoints; ++i) q[i] = 0.5 * (arm.q_min[i] + arm.q_max[i]);
    auto bus = std::make_unique<FakeTransport>();
    bus_ = bus.get();
    bus_->on_send = [this](const CanFrame& f) { answer(f); };
    backend_ = std::make_unique<CanBackend>(std::move(bus), config);
  }

  CanBackend& backend() { return *backend_; }
  FakeTransport& bus() { return *bus_; }

  std::array<double, kArmJoints> q{};
  std::array<double, kArmJoints> tau{};  // [N m] joint; what the 08bfade reply packs as its peak
  std::array<double, kFingerJoints> finger_tau{};  // [N m] the board's joint state
  std::array<bool, kDevices> muted{};
  std::array<int, kArmJoints> answers_as{-1, -1, -1, -1, -1, -1, -1};

 private:
  void answer(const CanFrame& f) {
    const BoardIds& ids = config_.gripper.ids;
    if (f.fd() || f.id == ids.mode) {
      if (muted[kArmJoints]) return;
      GripperJoints joints;
      joints.tau = finger_tau;
      bus_->deliver(encode_gripper_joints(ids, joints, config_.gripper.ranges));
      bus_->deliver(encode_gripper_sensors(ids, GripperSensors{}, config_.gripper.ranges));
      return;
    }
    for (int i = 0; i < kArmJoints; ++i) {
      if (config_.motors[i].id != f.id || muted[i]) continue;
      const int as = answers_as[i] >= 0 ? answers_as[i] : i;
      const MotorConfig& m = config_.motors[as];
      bus_->deliver(encode_motor_reply(config_.master_id, joint_to_reply({q[as], 0.0, tau[as]}, m),
                                       m.ranges));
    }
  }

  CanConfig config_;
  FakeTransport* bus_ = nullptr;
  std::unique_ptr<CanBackend> backend_;
};

CanConfig fast_config() {
  const Scenario lab = rg::testing::with_lab_drives(Scenario{});
  CanConfig c =
      default_can_config(lab.hw, lab.rates.controller_hz, lab.sensors.contact_force_floor);
  c.watchdog_timeout = 0.05;
  c.answer_timeout = 0.02;
  c.damping_time = 0.005;
  return c;
}

// Holds every joint where it is, limp.
class HoldStill final : public Controller {
 public:
  JointCommand update(const RobotState& state, const SensorFrame&, const Goal&) override {
    JointCommand c;
    for (int i = 0; i < kArmJoints; ++i) c.arm[i] = {state.arm_q[i], 0.0, 0.0, 1.0, 0.0};
    return c;
  }
};

// 90061ee's motor mode applies no command (fsm.c:68-69): configure() may talk to it (hw-check
// does), activate() refuses before any drive is sent enter-motor-mode.
TEST(CanBackendFake, ADriveThatAppliesNoCommandIsNeverPutInMotorMode) {
  rg::testing::SimClock clock;
  const rg::testing::SimClock::Participant me(clock);
  Scenario lab = rg::testing::with_lab_drives(Scenario{});
  lab.hw.drive_firmware = "08bfade,08bfade,08bfade,08bfade,90061ee,08bfade,08bfade";
  CanConfig c =
      default_can_config(lab.hw, lab.rates.controller_hz, lab.sensors.contact_force_floor);
  c.watchdog_timeout = 0.05;
  c.answer_timeout = 0.02;
  FakeRobot robot(c);
  ASSERT_NO_THROW(robot.backend().configure());
  EXPECT_THROW(robot.backend().activate(), ConfigError);
  for (const CanFrame& f : robot.bus().sent()) {
    std::uint8_t code = 0;
    EXPECT_FALSE(!f.fd() && is_special_pattern(f, code) && code == 0xFC)
        << "enter-motor-mode sent to CAN id " << f.id;
  }
}

TEST(CanBackendFake, ConfigureNamesTheDriveThatDoesNotAnswer) {
  // behaviour, not speed: the watchdog and the pacing on a simulated clock (support/sim_clock.h)
  rg::testing::SimClock clock;
  const rg::testing::SimClock::Participant me(clock);
  FakeRobot robot(fast_config());
  robot.muted[5] = true;
  try {
    robot.backend().configure();
    FAIL() << "configure() should have thrown";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("motor j6 (CAN id 6) did not answer"), std::string::npos)
        << e.what();
  }
}

TEST(CanBackendFake, TheLoopReadsWhatTheDrivesReplyAndSendsAFramePerDevice) {
  // behaviour, not speed: the watchdog and the pacing on a simulated clock (support/sim_clock.h)
  rg::testing::SimClock clock;
  const rg::testing::SimClock::Participant me(clock);
  FakeRobot robot(fast_config());
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  ASSERT_TRUE(b.active());
  const std::size_t sent_before = robot.bus().sent().size();
  HoldStill controller;
  NoPacing pacing;
  ControlLoop loop(b, controller, pacing);
  LoopHooks hooks;
  int ticks = 0;
  hooks.stop = [&](const RobotState&, const SensorFrame&) { return ticks++ == 5; };
  RobotState state;
  SensorFrame sensors;
  const LoopEnd end = loop.run(Goal{}, state, sensors, hooks);
  EXPECT_EQ(end.status, Status::kOk) << b.fault();
  EXPECT_EQ(end.ticks, 5u);
  for (int i = 0; i < kArmJoints; ++i) EXPECT_NEAR(state.arm_q[i], robot.q[i], 2e-3) << i;
  // seven drive commands and the board's two command frames per tick
  EXPECT_EQ(robot.bus().sent().size() - sent_before, 5u * (kArmJoints + 2));
  EXPECT_EQ(b.wrong_motor_replies(), 0u);
  b.deactivate();
  EXPECT_TRUE(b.fault().empty()) << b.fault();
  EXPECT_NE(b.report().find("stop: deactivated"), std::string::npos) << b.report();
}

TEST(CanBackendFake, AReplyFromTheWrongMotorIsCountedAndNotUsed) {
  // behaviour, not speed: the watchdog and the pacing on a simulated clock (support/sim_clock.h)
  rg::testing::SimClock clock;
  const rg::testing::SimClock::Participant me(clock);
  FakeRobot robot(fast_config());
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  robot.q[4] += 0.3;
  robot.answers_as[2] = 4;  // drive j3 answers with j5's id and position
  RobotState state;
  SensorFrame sensors;
  HoldStill controller;
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(b.read(state, sensors), Status::kOk) << b.fault();
    ASSERT_EQ(b.write(controller.update(state, sensors, Goal{})), Status::kOk) << b.fault();
  }
  ASSERT_EQ(b.read(state, sensors), Status::kOk) << b.fault();
  EXPECT_GE(b.wrong_motor_replies(), 2u);
  EXPECT_NE(b.report().find("from the wrong motor (last: reply from motor 5 where"),
            std::string::npos)
      << b.report();
  EXPECT_NEAR(state.arm_q[4], robot.q[4], 2e-3);  // j5's own replies still count
}

TEST(CanBackendFake, ASilentDriveTripsTheWatchdogAndTheRingKeepsTheLastTicks) {
  // behaviour, not speed: the watchdog and the pacing on a simulated clock (support/sim_clock.h)
  rg::testing::SimClock clock;
  const rg::testing::SimClock::Participant me(clock);
  const CanConfig config = fast_config();
  FakeRobot robot(config);
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  HoldStill controller;
  DeadlinePacing pacing(1.0 / config.loop_hz, {monotonic_now, sleep_until});
  ControlLoop loop(b, controller, pacing, 20);
  LoopHooks hooks;
  int ticks = 0;
  hooks.stop = [&](const RobotState&, const SensorFrame&) {
    if (++ticks == 10) robot.muted[1] = true;
    return ticks > 5000;
  };
  RobotState state;
  SensorFrame sensors;
  const LoopEnd end = loop.run(Goal{}, state, sensors, hooks);
  EXPECT_EQ(end.status, Status::kError);
  EXPECT_NE(b.fault().find("watchdog: motor j2 (CAN id 2) sent no reply"), std::string::npos)
      << b.fault();
  EXPECT_FALSE(b.active());
  ASSERT_EQ(loop.records().size(), 20);
  const std::string path = rg::testing::test_root() + "/can_fault_records.csv";
  loop.records().write_csv(path);
  std::FILE* f = std::fopen(path.c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::fclose(f);
}

TEST(CanBackendFake, ABusThatFailsStopsTheRobotWithItsError) {
  // behaviour, not speed: the watchdog and the pacing on a simulated clock (support/sim_clock.h)
  rg::testing::SimClock clock;
  const rg::testing::SimClock::Participant me(clock);
  FakeRobot robot(fast_config());
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  RobotState state;
  SensorFrame sensors;
  ASSERT_EQ(b.read(state, sensors), Status::kOk);
  robot.bus().fail("bus-off");
  EXPECT_EQ(b.read(state, sensors), Status::kError);
  EXPECT_NE(b.fault().find("fake0: bus-off"), std::string::npos) << b.fault();
}

}  // namespace
}  // namespace rg::hw

namespace rg::hw {
namespace {

TEST(CanBackendFake, AWrappedReplyTorqueIsAFaultNamingTheDrive) {
  FakeRobot robot(fast_config());
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  RobotState state;
  SensorFrame sensors;
  HoldStill controller;
  // j3 near the top of its +-21.84 N m field, then past it: +22.0 is packed as -21.69 (no clamp)
  for (double t : {21.7, 22.0}) {
    robot.tau[2] = t;
    if (b.read(state, sensors) != Status::kOk) break;
    ASSERT_EQ(b.write(controller.update(state, sensors, Goal{})), Status::kOk) << b.fault();
  }
  EXPECT_EQ(b.read(state, sensors), Status::kError);
  EXPECT_EQ(b.fault().rfind("motor j3 (CAN id 3): reply torque wrapped (21.69 -> -21.69 N m", 0),
            0u)
      << b.fault();
  EXPECT_EQ(b.wraps().drive_torque, 1u);
  EXPECT_NE(b.report().find("wrapped fields: 1 (position 0, drive torque 1, board torque 0)"),
            std::string::npos)
      << b.report();
}

}  // namespace
}  // namespace rg::hw

namespace rg::hw {
namespace {

TEST(CanBackendFake, AWrappedBoardTorqueIsCountedAndDoesNotStopTheRobot) {
  FakeRobot robot(fast_config());
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  RobotState state;
  SensorFrame sensors;
  HoldStill controller;
  // the left MCP at 1.40 N m, then 1.5: past the board's +-1.44 field it is packed as -1.381
  for (double t : {1.40, 1.5, 1.5}) {
    robot.finger_tau[1] = t;
    ASSERT_EQ(b.read(state, sensors), Status::kOk) << b.fault();
    ASSERT_EQ(b.write(controller.update(state, sensors, Goal{})), Status::kOk) << b.fault();
  }
  ASSERT_EQ(b.read(state, sensors), Status::kOk) << b.fault();
  EXPECT_NEAR(state.finger_tau[1], -1.381, 0.01);  // passed on as sent
  EXPECT_EQ(b.wraps().board_torque, 1u);
  EXPECT_NE(b.report().find("wrapped fields: 1 (position 0, drive torque 0, board torque 1)"),
            std::string::npos)
      << b.report();
}

TEST(CanBackendFake, ATorqueStepNoCurrentCanWrapToIsAMeasurement) {
  // the step a loaded host gave j2 (CanCli.RunAgainstTheEmulatorInAnotherProcess): a late command
  // moved the setpoint on and the drive's torque followed; as a wrap it would be -29.6 N m, past
  // what its 40 A can make, so the robot goes on
  FakeRobot robot(fast_config());
  CanBackend& b = robot.backend();
  b.configure();
  b.activate();
  RobotState state;
  SensorFrame sensors;
  HoldStill controller;
  for (double t : {-9.77, 14.06, 14.0}) {
    robot.tau[1] = t;
    ASSERT_EQ(b.read(state, sensors), Status::kOk) << b.fault();
    ASSERT_EQ(b.write(controller.update(state, sensors, Goal{})), Status::kOk) << b.fault();
  }
  EXPECT_EQ(b.wraps().drive_torque, 0u);
}

}  // namespace
}  // namespace rg::hw
