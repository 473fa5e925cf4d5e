// The reply watchdog: exact on a given clock, and on the emulated robot it stops everything the
// safe way (damping, then exit motor mode) and names the silent device.

#include "hw/watchdog.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hw/stop_signal.h"
#include "support/emulated_robot.h"

namespace rg::hw {
namespace {

TEST(Watchdog, TripsOnlyAfterTheTimeoutAndNamesTheSilentDevice) {
  Watchdog w(0.010);
  w.arm(1.000);
  for (int i = 0; i < kDevices; ++i) w.feed(i, 1.004);
  EXPECT_EQ(w.expired(1.0139), -1);  // up to 10 ms of silence is allowed
  for (int i = 0; i < kDevices; ++i) {
    if (i != 3) w.feed(i, 1.012);
  }
  EXPECT_EQ(w.expired(1.0141), 3);
  EXPECT_NEAR(w.silence(3, 1.0141), 0.0101, 1e-12);
  // the longest-silent device is the one reported
  w.feed(3, 1.013);
  EXPECT_EQ(w.expired(1.030), 0);
  // an old stamp does not move a device's clock back
  w.feed(3, 1.0);
  EXPECT_NEAR(w.silence(3, 1.02), 0.007, 1e-12);
}

using testing::EmulatedRobot;
using testing::HoldAndClose;

// Runs the loop, muting `mute_device` after `cycles_before` cycles, until read/write fail; returns
// the number of good cycles after the mute.
int cycles_after_muting(EmulatedRobot& robot, int mute_device, int cycles_before, Status& why) {
  CanBackend& b = robot.backend();
  HoldAndClose controller(robot.scenario());
  RobotState state;
  SensorFrame sensors;
  int after = 0;
  for (int k = 0; k < 3000; ++k) {
    if (k == cycles_before) robot.emulator().set_muted(mute_device, true);
    why = robot.read(state, sensors);
    if (why != Status::kOk) return after;
    if (k >= cycles_before) ++after;
    why = b.write(controller.update(state, sensors, Goal{}));
    if (why != Status::kOk) return after;
  }
  return after;
}

// Every drive off after exactly one exit, damped before it; the board disabled, damped before.
void expect_each_exited_once_damped_then_off(const Emulator& e) {
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_FALSE(e.drive(i).enabled) << i;
    EXPECT_EQ(e.drive(i).exits, 1) << i;
    EXPECT_TRUE(e.drive(i).damped_before_exit) << i;
  }
  // eb563df has no disable: the stop leaves the board in current control with a limp command
  EXPECT_GE(e.board().disables, 1);
  EXPECT_TRUE(e.board().damped_before_disable);
}

class WatchdogTrip : public ::testing::TestWithParam<int> {};

TEST_P(WatchdogTrip, WithinItsTimeAndLeavesEveryMotorInDamping) {
  const int device = GetParam();
  Scenario s;
  CanConfig config = testing::test_config(s);
  config.watchdog_timeout = 0.05;
  config.answer_timeout = 0.1;  // the muted device never confirms its exit
  // lockstep (support/sim_clock.h): on the wall clock a loaded machine that stalls the emulator's
  // thread for 50 ms silences every device at once, and the trip may name a healthy one first
  rg::testing::SimClock clock;
  EmulatedRobot robot(config, s, {}, testing::Buses::kOne, &clock);
  robot.backend().activate();
  Status why = Status::kOk;
  const int after = cycles_after_muting(robot, device, 30, why);
  EXPECT_EQ(why, Status::kError);
  // every good cycle is at least a period long on average, and at each one the silence was
  // within the timeout: at most timeout / period (+ the cycle in flight and the mute's own)
  const double period = 1.0 / config.loop_hz;
  EXPECT_LE(after, static_cast<int>(config.watchdog_timeout / period) + 3);
  const std::string& fault = robot.backend().fault();
  EXPECT_NE(fault.find("watchdog: " + device_name(config, device)), std::string::npos) << fault;
  robot.stop();
  expect_each_exited_once_damped_then_off(robot.emulator());
}

INSTANTIATE_TEST_SUITE_P(Devices, WatchdogTrip, ::testing::Values(3, kArmJoints));

TEST(CanBackendSafety, NonFiniteCommandStopsTheRobot) {
  Scenario s;
  EmulatedRobot robot(testing::test_config(s), s);
  CanBackend& b = robot.backend();
  b.activate();
  RobotState state;
  SensorFrame sensors;
  ASSERT_EQ(robot.read(state, sensors), Status::kOk);
  JointCommand c = HoldAndClose(s).update(state, sensors, Goal{});
  c.arm[4].tau_ff = std::nan("");
  EXPECT_EQ(b.write(c), Status::kError);
  EXPECT_NE(b.fault().find("non-finite command for arm j5"), std::string::npos) << b.fault();
  EXPECT_EQ(robot.read(state, sensors), Status::kError);  // stays stopped
  robot.stop();
  expect_each_exited_once_damped_then_off(robot.emulator());
  // no command with the NaN reached any drive: they only saw damping after activation
  for (int i = 0; i < kArmJoints; ++i) EXPECT_EQ(robot.emulator().drive(i).command.kp, 0.0);
}

TEST(CanBackendSafety, StopRequestIsAnOrderlyStop) {
  Scenario s;
  EmulatedRobot robot(testing::test_config(s), s);
  CanBackend& b = robot.backend();
  b.activate();
  RobotState state;
  SensorFrame sensors;
  ASSERT_EQ(robot.read(state, sensors), Status::kOk);
  StopSignal::request();  // what Ctrl-C does
  EXPECT_EQ(robot.read(state, sensors), Status::kStop);
  StopSignal::clear();
  EXPECT_TRUE(b.fault().empty());
  EXPECT_NE(b.stop_reason().find("Ctrl-C"), std::string::npos);
  robot.stop();
  expect_each_exited_once_damped_then_off(robot.emulator());
}

TEST(CanBackendSafety, LostPeerStopsTheRobot) {
  Scenario s;
  EmulatedRobot robot(testing::test_config(s), s);
  CanBackend& b = robot.backend();
  b.activate();
  RobotState state;
  SensorFrame sensors;
  ASSERT_EQ(robot.read(state, sensors), Status::kOk);
  robot.stop();
  robot.unplug();
  HoldAndClose controller(s);
  Status st = Status::kOk;
  for (int k = 0; k < 100 && st == Status::kOk; ++k) {
    st = b.write(controller.update(state, sensors, Goal{}));
    if (st == Status::kOk) st = robot.read(state, sensors);
  }
  EXPECT_EQ(st, Status::kError);
  EXPECT_NE(b.fault().find("refused"), std::string::npos) << b.fault();
}

}  // namespace
}  // namespace rg::hw
