// The devices from power-up, as their firmware runs (hw/README.md "Power-up"): the gripper board
// (eb563df dxl_main) silent until a mode frame, deaf during its Dynamixel start-up, then
// streaming; the drives in their menu, where alone the zero frame is taken; and the backend and
// hw-check speaking to them in that order. Times are lower bounds (never load-dependent).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "hw/hw_check.h"
#include "support/emulated_robot.h"
#include "support/fake_transport.h"

namespace rg::hw {
namespace {

TEST(BoardBoot, SilentUntilTheModeFrameThenDeafDuringItsStartUpThenStreaming) {
  Scenario s;
  CanConfig config = testing::test_config(s);
  config.gripper.startup = 0.2;
  UdpTransport robot("127.0.0.1", 0, UdpTransport::Role::kBind);
  Emulator e(s, config, robot);
  UdpTransport ctl("127.0.0.1", robot.local_port(), UdpTransport::Role::kConnect);
  const BoardIds& ids = config.gripper.ids;
  const GripperRanges& g = config.gripper.ranges;
  // a command before any mode frame: taken (its wait loop has the receive interrupt on), and it
  // tells the emulator where to send; still no state
  GripperCommand firm{};
  for (auto& t : firm) t = {0.3, 0.0, 2.0, 0.05, 0.0};
  for (const CanFrame& f : encode_gripper_command(ids, firm, JointTarget{}, g)) ctl.send(f);
  ASSERT_EQ(e.serve([] { return false; }, 0.3), Status::kOk) << e.fault();
  RxFrame rx;
  int before = 0;
  while (ctl.receive(rx) == RxResult::kFrame) ++before;
  EXPECT_EQ(before, 0);
  EXPECT_EQ(e.board().boot, BoardBoot::kWaitingForMode) << e.summary();
  EXPECT_EQ(e.board().commands, 1);
  EXPECT_NEAR(e.board().command[1].kp, 2.0, 0.01);
  // the mode frame, then a limp command at once: the start-up has begun, so that one is lost
  const double mode_sent = monotonic_now();
  ctl.send(encode_board_mode(ids, BoardMode::kCurrentControl));
  for (const CanFrame& f : encode_gripper_command(ids, GripperCommand{}, JointTarget{}, g)) {
    ctl.send(f);
  }
  ASSERT_EQ(e.serve([&] { return e.board().state_frames > 0; }, 10.0), Status::kOk) << e.fault();
  ASSERT_EQ(e.board().boot, BoardBoot::kStreaming) << e.summary();
  EXPECT_GE(e.board().streaming_since - mode_sent, config.gripper.startup);
  EXPECT_EQ(e.board().ignored_in_startup, 2);
  EXPECT_NEAR(e.board().command[1].kp, 2.0, 0.01);  // the command from before the mode frame
  int joints = 0;
  while (ctl.receive(rx) == RxResult::kFrame) joints += rx.frame.id == ids.joint_state;
  EXPECT_GE(joints, 1);
}

TEST(BoardBoot, ADriveTakesTheZeroFrameInItsMenuOnly) {
  Scenario s;
  CanConfig config = testing::test_config(s);
  // j1's joint zero away from its home angle, so a taken zero frame shows in its reply
  config.motors[0].offset = -1.0;
  UdpTransport robot("127.0.0.1", 0, UdpTransport::Role::kBind);
  Emulator e(s, config, robot);
  UdpTransport ctl("127.0.0.1", robot.local_port(), UdpTransport::Role::kConnect);
  const MotorConfig& m = config.motors[0];
  auto reply_p = [&](MotorFrameKind kind) {
    ctl.send(encode_motor_special(m.id, kind));
    EXPECT_EQ(e.serve([] { return false; }, 0.02), Status::kOk) << e.fault();
    RxFrame rx;
    double p = NAN;
    DecodeStats stats;
    while (ctl.receive(rx) == RxResult::kFrame) {
      MotorReply r;
      if (decode_motor_reply(rx.frame, config.master_id, int(m.id), m.ranges, r, stats) ==
          DecodeResult::kOk) {
        p = r.p;
      }
    }
    return p;
  };
  const double at_rest = reply_p(MotorFrameKind::kExit);
  ASSERT_GT(std::abs(at_rest), 0.1);
  reply_p(MotorFrameKind::kEnter);
  // in motor mode the zero frame is answered and ignored (fsm.c: ZERO_CMD under MENU_MODE only)
  EXPECT_NEAR(reply_p(MotorFrameKind::kZero), at_rest, 0.05);
  reply_p(MotorFrameKind::kExit);
  reply_p(MotorFrameKind::kZero);  // in the menu: taken (the reply to it was packed before)
  EXPECT_NEAR(reply_p(MotorFrameKind::kExit), 0.0, 0.05);
}

// eb563df's start-up, added up from its source: Dynamixel_Startup_Routine (startup_dxl.cpp:36-235)
// over its four Dynamixel buses of 3, 3, 2 and 1 ids (dxl_control.cpp:53-60). Per id it writes
// two EEPROM values, each followed by HAL_Delay(200) (SetRetDelTime, SetControlMode:
// XM430_bus.cpp:358, 375), then HAL_Delay(100) twice; 100 ms after each bus; then 100 ms per id
// for the profiles, 500 ms at the home pose and 100 ms per id for the gains. A default wait
// shorter than that reports a freshly powered board as silent.
TEST(BoardBoot, TheDefaultStartUpIsTheFirmwaresOwnDelaysAndTheWaitCoversIt) {
  const int ids_per_bus[] = {3, 3, 2, 1};
  double ms = 0.0;
  for (int ids : ids_per_bus) ms += ids * (200 + 200 + 100 + 100) + 100;  // enable, per bus
  ms += 9 * 100;                                                          // velocity profiles
  ms += 500;                                                              // home pose
  ms += 9 * 100;                                                          // gains
  EXPECT_DOUBLE_EQ(ms, 8100.0);
  const CanConfig config = default_can_config(HwConfig{}, 300.0, 0.05);
  EXPECT_NEAR(config.gripper.startup, ms * 1e-3, 1e-9);
  // the mode frame can wait up to one 500 ms poll of dxl_main (dxl_control.cpp:758-762) before
  // the start-up begins; the default wait covers both with the margin of board_startup_timeout
  EXPECT_GE(board_startup_timeout(config), config.gripper.mode_poll + ms * 1e-3 + 1.0);
}

TEST(BoardBoot, ConfigureSendsTheModeFrameFirstAndWaitsOutTheStartUp) {
  Scenario s;
  CanConfig config = testing::test_config(s);
  config.answer_timeout = 0.1;
  config.gripper.startup = 0.3;  // longer than answer_timeout: the old order gave up before it
  testing::EmulatedRobot robot(config, s);
  std::vector<std::string> lines;
  robot.backend().set_progress([&](const std::string& l) { lines.push_back(l); });
  ASSERT_NO_THROW(robot.backend().configure());
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("waiting up to "), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("for the gripper board's start-up (mode frame sent"), std::string::npos)
      << lines[0];
  EXPECT_NE(lines[1].find("gripper board (CAN id 1) streams, "), std::string::npos) << lines[1];
}

TEST(BoardBoot, TheBoardsLimpCommandAndModeFrameGoBeforeAnyDrivePing) {
  const Scenario lab = rg::testing::with_lab_drives(Scenario{});
  CanConfig c = default_can_config(lab.hw, lab.rates.controller_hz, 0.05);
  c.answer_timeout = 0.02;
  c.gripper.mode_poll = 0.01;
  c.gripper.startup = 0.01;
  auto bus = std::make_unique<testing::FakeTransport>();
  testing::FakeTransport* fake = bus.get();
  fake->on_send = [&](const CanFrame& f) {
    // drives answer; the board stays silent (never started)
    if (!f.fd() && f.id >= 1 && f.id <= 7) {
      const MotorConfig& m = c.motors[f.id - 1];
      fake->deliver(encode_motor_reply(c.master_id, joint_to_reply({0.0, 0.0, 0.0}, m), m.ranges));
    }
  };
  CanBackend b(std::move(bus), c);
  try {
    b.configure();
    FAIL() << "configure() should have thrown";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gripper board (CAN id 1) sent no joint state (id 1) and no sensor frame "
                        "(id 2) within "),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("of its mode frame (id 80)"), std::string::npos) << what;
    EXPECT_NE(what.find("streams only after the mode frame"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  const auto& sent = fake->sent();
  ASSERT_GE(sent.size(), 3u);
  EXPECT_EQ(sent[0].id, c.gripper.ids.left_command);
  EXPECT_EQ(sent[1].id, c.gripper.ids.right_command);
  EXPECT_EQ(sent[2].id, c.gripper.ids.mode);
  EXPECT_EQ(sent[2].data[7], 0xFC);
}

TEST(BoardBoot, HwCheckStartsTheBoardAndSaysWhatWasNeverHeard) {
  Scenario s;
  CanConfig config = testing::test_config(s);
  config.answer_timeout = 0.1;
  config.gripper.startup = 0.3;
  testing::EmulatedRobot robot(config, s, {}, testing::Buses::kTwo);
  UdpTransport to("127.0.0.1", robot.robot_arm_bus().local_port(), UdpTransport::Role::kConnect);
  UdpTransport to_board("127.0.0.1", robot.robot_board_bus().local_port(),
                        UdpTransport::Role::kConnect);
  std::vector<std::string> lines;
  const HwCheckResult r =
      hw_check(BusPair{&to, &to_board}, config, [&](const std::string& l) { lines.push_back(l); });
  EXPECT_TRUE(r.mismatch.empty()) << r.mismatch << "\n" << r.report;
  EXPECT_EQ(lines.size(), 1u);
  EXPECT_NE(r.report.find("seen: joints 48 FD, sensors 48 FD (streaming "), std::string::npos)
      << r.report;
  // the sensor frame's bytes 26..45, raw, with the phalanx-1 quirk said
  EXPECT_NE(r.report.find("gripper board sensors: palm ToF "), std::string::npos) << r.report;
  EXPECT_NE(r.report.find("phalanx FSR 1 not sent (eb563df)"), std::string::npos) << r.report;
  // a board bus with nobody on it
  UdpTransport nobody("127.0.0.1", 0, UdpTransport::Role::kBind);
  UdpTransport board("127.0.0.1", nobody.local_port(), UdpTransport::Role::kConnect);
  const HwCheckResult silent = hw_check(BusPair{&to, &board}, config);
  robot.stop();
  EXPECT_NE(silent.mismatch.find("gripper board (CAN id 1) sent no state frame (ids 1, 2) within"),
            std::string::npos)
      << silent.mismatch;
  EXPECT_EQ(silent.mismatch.find("flash"), std::string::npos) << silent.mismatch;
}

}  // namespace
}  // namespace rg::hw
