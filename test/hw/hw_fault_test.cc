// Hardware-side faults injected by the emulator (EmulatorFaults), against the CAN backend over UDP
// on 127.0.0.1: lost replies, a reply naming the wrong motor, corrupted frames and a gripper
// board that falls silent each end in the watchdog's damping stop within its time, and the stop
// message names the device and the fault. Frames that are corrupt or from the wrong motor are
// counted and never used. The stop is bounded in the emulator's own clock instants
// (expect_stop_in_time). Every test runs in lockstep on a simulated clock (support/sim_clock.h):
// a loaded machine delaying a healthy drive's reply can neither trip the watchdog first nor turn
// a late reply into a lost one (issue 31).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hw/socket_io.h"
#include "support/emulated_robot.h"

namespace rg::hw {
namespace {

using testing::EmulatedRobot;
using testing::HoldAndClose;

constexpr double kFaultsAfter = 0.15;  // [s] simulated: clean cycles first

struct LoopResult {
  Status why = Status::kOk;
  int cycles = 0;
  double last_good = 0.0;   // [s] monotonic_now() of the last good read
  double stopped_by = 0.0;  // [s] monotonic_now() once the stopping read returned
  double q5_error = 0.0;    // [rad] largest |q5 - q5 at the start| the backend reported
};

// The backend's clock is monotonic_now() less its activation instant.
double epoch(const CanBackend& b) { return monotonic_now() - b.now(); }

LoopResult run_until_stop(EmulatedRobot& robot, int max_cycles = 3000) {
  CanBackend& b = robot.backend();
  HoldAndClose controller(robot.scenario(), 10.0);  // holds the hand open, the arm still
  RobotState state;
  SensorFrame sensors;
  LoopResult r;
  double q5_start = NAN;
  for (; r.cycles < max_cycles; ++r.cycles) {
    r.why = robot.read(state, sensors);
    if (r.why != Status::kOk) {
      r.stopped_by = monotonic_now();
      return r;
    }
    r.last_good = state.time + epoch(b);
    if (std::isnan(q5_start)) q5_start = state.arm_q[4];
    r.q5_error = std::max(r.q5_error, std::abs(state.arm_q[4] - q5_start));
    r.why = b.write(controller.update(state, sensors, Goal{}));
    if (r.why != Status::kOk) return r;
  }
  return r;
}

void expect_all_damped_then_off(const Emulator& e) {
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_FALSE(e.drive(i).enabled) << i;
    EXPECT_TRUE(e.drive(i).damped_before_exit) << i;
  }
  // eb563df has no disable: the stop leaves the board in current control with a limp command
  EXPECT_GE(e.board().disables, 1);
  EXPECT_TRUE(e.board().damped_before_disable);
}

CanConfig fault_config(const Scenario& s) {
  CanConfig c = testing::test_config(s);
  // 30 periods: a clean stream must stall this long for a spurious trip, far beyond the few
  // scheduler periods (about 12 ms each on 2 cores) a loaded machine delays a thread
  c.watchdog_timeout = 0.1;
  c.answer_timeout = 0.1;  // a silent device never confirms its exit
  return c;
}

// The stop is bounded by the emulator's own wall-clock instants, not by its simulated `after`
// (the simulation lags wall time on a loaded host), so these bounds hold however late either
// thread is scheduled. Loopback replies carry the kernel's receive stamp, taken in the sender's
// send call; mapping it to the monotonic clock costs up to 1 ms (udp_transport_test).
//  - upper: at the last good read every device's silence was within the timeout, and a faulted
//    device's last usable reply was sent before its fault began: last_good <= began + timeout.
//  - lower: the stopping read found a device silent for longer than the timeout since a reply
//    stamped no earlier than that device's last clean one: stopped_by > last clean + timeout.
void expect_stop_in_time(const LoopResult& r, const CanConfig& c, EmulatedRobot& robot) {
  robot.stop();  // the emulator is inspected only while it does not serve
  const Emulator& e = robot.emulator();
  constexpr double kStamp = 1e-3;  // [s]
  double began = INFINITY, clean = INFINITY;
  for (int d = 0; d < kDevices; ++d) {
    if (!std::isnan(e.fault_began(d))) began = std::min(began, e.fault_began(d));
    if (!std::isnan(e.last_clean_reply(d))) clean = std::min(clean, e.last_clean_reply(d));
  }
  EXPECT_EQ(r.why, Status::kError);
  ASSERT_TRUE(std::isfinite(began)) << "the fault never acted";
  EXPECT_LE(r.last_good, began + c.watchdog_timeout + kStamp);
  EXPECT_GT(r.stopped_by, clean + c.watchdog_timeout - kStamp);
}

TEST(HwFaults, LostRepliesTripTheWatchdogAndAreCounted) {
  const Scenario s;
  const CanConfig config = fault_config(s);
  EmulatorFaults f;
  f.after = kFaultsAfter;
  f.drop_replies = 1.0;
  rg::testing::SimClock clock;
  EmulatedRobot robot(config, s, f, testing::Buses::kOne, &clock);
  robot.backend().activate();
  const LoopResult r = run_until_stop(robot);
  expect_stop_in_time(r, config, robot);
  const std::string& fault = robot.backend().fault();
  // every device falls silent at once; the board's state timer (500 Hz) and the drives'
  // replies (one per cycle) race for the first trip
  if (fault.rfind("watchdog: motor j", 0) == 0) {
    EXPECT_NE(fault.find("of its replies missing"), std::string::npos) << fault;
  } else {
    EXPECT_EQ(fault.rfind("watchdog: gripper board", 0), 0u) << fault;
  }
  EXPECT_EQ(robot.backend().wrong_motor_replies(), 0u) << robot.backend().fault();
  robot.stop();
  expect_all_damped_then_off(robot.emulator());
}

TEST(HwFaults, APartOfTheRepliesLostIsCountedAtItsRate) {
  const Scenario s;
  CanConfig config = fault_config(s);
  config.watchdog_timeout = 0.5;  // 0.3^150: this test is about counting, not tripping
  EmulatorFaults f;
  f.drop_replies = 0.3;
  f.after = 0.05;  // after activation; 15 of the 600 cycles are clean
  rg::testing::SimClock clock;
  EmulatedRobot robot(config, s, f, testing::Buses::kOne, &clock);
  robot.backend().activate();
  const int cycles = 600;
  const LoopResult r = run_until_stop(robot, cycles);
  ASSERT_EQ(r.why, Status::kOk) << robot.backend().fault();
  std::uint64_t missing = 0;
  for (int i = 0; i < kArmJoints; ++i) missing += robot.backend().missing_replies()[i];
  // 4200 requests, binomial sigma = sqrt(0.21 / 4200) = 0.7 %; 2.5 % clean cycles, the last two
  // cycles in flight
  EXPECT_NEAR(static_cast<double>(missing) / (kArmJoints * cycles), 0.3, 0.05);
  // the board's frames carry no sequence number in eb563df and come on its own timer, so their
  // losses cannot be counted (only a silence trips the watchdog)
  EXPECT_EQ(robot.backend().missing_replies()[kArmJoints], 0u);
  EXPECT_EQ(robot.backend().wrong_motor_replies(), 0u) << robot.backend().fault();
}

TEST(HwFaults, AReplyNamingTheWrongMotorIsNeverUsed) {
  const Scenario s;
  const CanConfig config = fault_config(s);
  EmulatorFaults f;
  f.after = kFaultsAfter;
  f.wrong_id_drive = 2;  // j3's replies claim to be j5's
  f.wrong_id = 5;
  rg::testing::SimClock clock;  // lockstep: the trip is the backend's, not the scheduler's
  EmulatedRobot robot(config, s, f, testing::Buses::kOne, &clock);
  robot.backend().activate();
  const LoopResult r = run_until_stop(robot);
  expect_stop_in_time(r, config, robot);
  const std::string& fault = robot.backend().fault();
  EXPECT_EQ(fault.rfind("watchdog: " + device_name(config, 2), 0), 0u) << fault;
  EXPECT_NE(fault.find("reply from motor 5 where 3 expected"), std::string::npos) << fault;
  EXPECT_GT(robot.backend().wrong_motor_replies(), 0u);
  // j3 sits at q = 0, j5 elsewhere: had a misnamed reply been used, q5 would have jumped
  EXPECT_LT(r.q5_error, 0.01);
  robot.stop();
  expect_all_damped_then_off(robot.emulator());
}

TEST(HwFaults, CorruptFramesAreCountedNotUsedAndTripTheWatchdog) {
  const Scenario s;
  const CanConfig config = fault_config(s);
  EmulatorFaults f;
  f.after = kFaultsAfter;
  f.corrupt_replies = 1.0;
  rg::testing::SimClock clock;  // lockstep: the trip is the backend's, not the scheduler's
  EmulatedRobot robot(config, s, f, testing::Buses::kOne, &clock);
  robot.backend().activate();
  const LoopResult r = run_until_stop(robot);
  expect_stop_in_time(r, config, robot);
  const std::string& fault = robot.backend().fault();
  EXPECT_EQ(fault.rfind("watchdog: ", 0), 0u) << fault;
  EXPECT_NE(fault.find("corrupt frames"), std::string::npos) << fault;
  EXPECT_GT(robot.backend().transport().stats().rejected, 0u);
  // a used corrupt reply (one bit of p16 flipped at bit 10 or above) moves q5 by 0.39 rad or more;
  // the hold itself drifts by up to 13 mrad on a loaded 2-core machine (measured)
  EXPECT_LT(r.q5_error, 0.05);
  robot.stop();
  expect_all_damped_then_off(robot.emulator());
}

TEST(HwFaults, ASilentGripperBoardTripsTheWatchdogByName) {
  const Scenario s;
  const CanConfig config = fault_config(s);
  EmulatorFaults f;
  f.board_silent_after = kFaultsAfter;
  rg::testing::SimClock clock;  // lockstep: the trip is the backend's, not the scheduler's
  EmulatedRobot robot(config, s, f, testing::Buses::kOne, &clock);
  robot.backend().activate();
  const LoopResult r = run_until_stop(robot);
  expect_stop_in_time(r, config, robot);
  const std::string& fault = robot.backend().fault();
  EXPECT_EQ(fault.rfind("watchdog: " + device_name(config, kArmJoints) + " sent no reply for", 0),
            0u)
      << fault;
  robot.stop();
  // the silent board still obeys: it was damped, then sent limp
  expect_all_damped_then_off(robot.emulator());
}

}  // namespace
}  // namespace rg::hw
