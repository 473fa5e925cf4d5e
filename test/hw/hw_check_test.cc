// hw-check with two buses against the emulator in-process: a board that is on the drives' bus
// (the buses joined) is heard there, reported and refused, even though the drives agree.

#include "hw/hw_check.h"

#include <gtest/gtest.h>

#include "support/emulated_robot.h"

namespace rg::hw {
namespace {

TEST(HwCheck, ABoardHeardOnTheArmsBusIsReportedAndRefused) {
  Scenario s;
  const CanConfig config = testing::test_config(s);
  // the emulator serves the drives and the board on one port: the board is on the arm's bus
  testing::EmulatedRobot robot(config, s);
  // as one bus first: all agree, and the board has had its mode frame (a board that never had
  // one is silent wherever it is wired)
  UdpTransport one("127.0.0.1", robot.robot_arm_bus().local_port(), UdpTransport::Role::kConnect);
  const HwCheckResult shared = hw_check(one, config);
  robot.stop();
  EXPECT_TRUE(shared.mismatch.empty()) << shared.mismatch << "\n" << shared.report;
  EXPECT_EQ(shared.report.find("wrong bus"), std::string::npos) << shared.report;
  robot.start();
  UdpTransport arm("127.0.0.1", robot.robot_arm_bus().local_port(), UdpTransport::Role::kConnect);
  UdpTransport nobody("127.0.0.1", 0, UdpTransport::Role::kBind);  // the board's bus: silent
  UdpTransport board("127.0.0.1", nobody.local_port(), UdpTransport::Role::kConnect);
  const HwCheckResult r = hw_check(BusPair{&arm, &board}, config);
  robot.stop();
  EXPECT_NE(r.report.find("motor j7 (CAN id 7): firmware 08bfade"), std::string::npos) << r.report;
  EXPECT_EQ(r.report.find("no reply"), std::string::npos) << r.report;  // every drive answered
  EXPECT_NE(r.report.find("wrong bus: "), std::string::npos) << r.report;
  EXPECT_NE(r.report.find(" gripper board frames on the arm bus " + arm.name()), std::string::npos)
      << r.report;
  EXPECT_EQ(r.report.find("wrong bus: 0 gripper board"), std::string::npos) << r.report;
  // the line is the wiring, not the silence it causes on the board's bus
  EXPECT_NE(r.mismatch.find("the buses are joined or swapped"), std::string::npos) << r.mismatch;
}

}  // namespace
}  // namespace rg::hw
