// `reflexgrasp emulate` and `reflexgrasp run --backend=can` as two processes over UDP, and the
// one-line errors of a missing bus.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "hw/udp_transport.h"
#include "support/cli_runner.h"
#include "wire/can_config.h"
#include "wire/mit_motor_codec.h"

namespace {

using rg::testing::run_cli;
using Result = rg::testing::CliResult;

const std::string kScenario = std::string(RG_SOURCE_DIR) + "/scenarios/table_cup.yaml";
// the drives as test/support/lab_drives.h flashes them (08bfade, I_MAX 40 A, KT 0.091, GR 6;
// KD_MAX widened to the scenario's arm.kd where that is above 5)
// The board boots as eb563df (silent until its mode frame), with a start-up of 50 ms instead of
// 8.1 s unless a test asks for the firmware's (kFirmwareBoot).
const std::string kFastBoot = " --set hw.board_startup=0.05", kFirmwareBoot;
const std::string kLab = "08bfade,08bfade,08bfade,08bfade,08bfade,08bfade,08bfade";
std::string lab_drives(const std::string& firmware =
                           "08bfade,08bfade,08bfade,08bfade,08bfade,"
                           "08bfade,08bfade",
                       const std::string& boot = kFastBoot) {
  return boot + " --set hw.drive_firmware=" + firmware +
         " --set hw.drive_i_max=[40,40,40,40,40,40,40]"
         " --set hw.drive_kt=[0.091,0.091,0.091,0.091,0.091,0.091,0.091]"
         " --set hw.drive_gr=[6,6,6,6,6,6,6] --set hw.drive_kd_max=[12,12,6,6,5,5,5]";
}

// what run and hw-check print while a freshly powered board starts up, for the default wait
std::string default_startup_wait() {
  char line[96];
  std::snprintf(
      line, sizeof(line), "waiting up to %.1f s for the gripper board's start-up",
      rg::hw::board_startup_timeout(rg::hw::default_can_config(rg::HwConfig{}, 300.0, 0.05)));
  return line;
}

int free_port() {
  rg::hw::UdpTransport probe("127.0.0.1", 0, rg::hw::UdpTransport::Role::kBind);
  return probe.local_port();
}

// Starts `reflexgrasp emulate` on a free UDP port for at most 20 s and waits until it answers;
// returns the bus ("udp:127.0.0.1:PORT") and leaves its pid in `pid_file`. With `board_bus`, the
// gripper board is served there instead.
std::string start_emulator(const std::string& out_file, const std::string& pid_file,
                           const std::string& board_bus = "", const std::string& boot = kFastBoot) {
  const int port = free_port();
  const std::string bus = "udp:127.0.0.1:" + std::to_string(port);
  // the emulator serves for a bounded time, so a failed run cannot leave it behind
  const std::string emulate = std::string(RG_CLI_PATH) + " emulate --scenario " + kScenario +
                              lab_drives(kLab, boot) + " --transport " + bus +
                              (board_bus.empty() ? "" : " --board-transport " + board_bus) +
                              " --duration 20 >" + out_file + " 2>&1 & echo $! >" + pid_file;
  if (std::system(emulate.c_str()) != 0) return "";
  // wait until it answers a ping (an exit-motor-mode frame to j1: harmless)
  rg::hw::UdpTransport ping("127.0.0.1", port, rg::hw::UdpTransport::Role::kConnect);
  rg::hw::RxFrame rx;
  for (int i = 0; i < 200; ++i) {
    // until it has bound the port, the ping comes back as "connection refused"
    ping.send(rg::hw::encode_motor_special(1, rg::hw::MotorFrameKind::kExit));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (ping.receive(rx) == rg::hw::RxResult::kFrame) return bus;
  }
  return "";
}

// Ctrl-C for the emulator (by its pid): it prints its summary and exits
void stop_emulator(const std::string& pid_file) {
  std::system(("kill -INT $(cat " + pid_file + ")").c_str());
}

TEST(CanCli, MissingSocketCanIsOneLineAndExitCode2) {
  const Result r = run_cli("run --scenario " + kScenario + " --backend=can --iface rgcan9");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
  EXPECT_NE(r.err.find("rgcan9"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ip link set rgcan9 up type can bitrate 1000000"), std::string::npos);
  EXPECT_NE(r.err.find("--transport udp:HOST:PORT"), std::string::npos);
}

TEST(CanCli, BadEmulatorFaultOptionsAreOneLineAndExitCode2) {
  for (const char* bad : {"--wrong-id 9:5", "--wrong-id 3", "--drop-replies 1.5",
                          "--corrupt-replies -0.1", "--board-silent-after -1", "--fault-seed -1",
                          "--fault-seed 99999999999999999999", "--fault-seed 1x"}) {
    const Result r = run_cli("emulate --scenario " + kScenario +
                             " --transport udp:127.0.0.1:0 --duration 0.1 " + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
    const std::string option = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
  }
}

TEST(CanCli, NoEmulatorListeningIsOneLineAndExitCode2) {
  int port = 0;
  {
    rg::hw::UdpTransport probe("127.0.0.1", 0, rg::hw::UdpTransport::Role::kBind);
    port = probe.local_port();
  }
  const Result r = run_cli("run --scenario " + kScenario + lab_drives() +
                           " --backend=can --transport udp:127.0.0.1:" + std::to_string(port));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("emulate"), std::string::npos) << r.err;
}

TEST(CanCli, ARunRefusesADriveWhoseFirmwareAppliesNoCommandBeforeAnyBusIsOpened) {
  // port 9 (discard): nothing is sent, the configuration is refused first
  const Result r = run_cli("run --scenario " + kScenario +
                           lab_drives("08bfade,08bfade,08bfade,08bfade,90061ee,08bfade,08bfade") +
                           " --backend=can --transport udp:127.0.0.1:9");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
  EXPECT_NE(r.err.find("hw.drive_firmware: drive j5 (CAN id 5) runs 90061ee"), std::string::npos)
      << r.err;
}

TEST(CanCli, RunAgainstTheEmulatorInAnotherProcess) {
  const std::string emu_out = rg::testing::test_temp_path(".emu"),
                    emu_pid = rg::testing::test_temp_path(".pid");
  // a board freshly powered, booting as eb563df does with its 8.1 s start-up: the first run
  // after power-up
  const std::string bus = start_emulator(emu_out, emu_pid, "", kFirmwareBoot);
  ASSERT_FALSE(bus.empty()) << rg::testing::slurp(emu_out);
  // the emulator is not a real-time process: on a loaded test machine its replies can be late
  const Result r = run_cli("run --scenario " + kScenario + lab_drives(kLab, kFirmwareBoot) +
                           " --backend=can --transport " + bus +
                           " --realtime=ignore --watchdog-ms 500 --set task.time_limit=0.6");
  stop_emulator(emu_pid);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("loop: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("jitter p99"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 rejected"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(default_startup_wait()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gripper board (CAN id 1) streams, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stop: deactivated"), std::string::npos) << r.out;
}

TEST(CanCli, HwCheckAgreesWithTheEmulatorAndRefusesAWrongFirmwareVersion) {
  const std::string emu_out = rg::testing::test_temp_path(".emu"),
                    emu_pid = rg::testing::test_temp_path(".pid");
  // freshly powered: hw-check is the first thing it hears, and waits out its 8.1 s start-up
  const std::string bus = start_emulator(emu_out, emu_pid, "", kFirmwareBoot);
  ASSERT_FALSE(bus.empty()) << rg::testing::slurp(emu_out);
  const std::string check =
      "hw-check --scenario " + kScenario + " --backend=can --transport " + bus;
  const Result ok = run_cli(check + lab_drives(kLab, kFirmwareBoot));
  // j3 configured as 63b3d11 (6-byte replies) while the drive sends 08bfade's 7 bytes
  const Result wrong = run_cli(check + lab_drives("08bfade,08bfade,63b3d11,08bfade,08bfade,"
                                                  "08bfade,08bfade"));
  stop_emulator(emu_pid);
  EXPECT_EQ(ok.code, 0) << ok.out << ok.err;
  EXPECT_TRUE(ok.err.empty()) << ok.err;
  EXPECT_NE(ok.out.find("motor j7 (CAN id 7): firmware 08bfade (7-byte replies)"),
            std::string::npos)
      << ok.out;
  EXPECT_NE(ok.out.find("t -21.84..21.84 N m"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("gripper board: firmware eb563df"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find(default_startup_wait()), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("(streaming "), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("every device agrees"), std::string::npos) << ok.out;
  EXPECT_EQ(wrong.code, 2) << wrong.out << wrong.err;
  EXPECT_EQ(wrong.err.find('\n'), wrong.err.size() - 1) << wrong.err;  // exactly one line
  EXPECT_NE(wrong.err.find("motor j3 (CAN id 3) replies with 7 bytes but hw.drive_firmware names "
                           "63b3d11"),
            std::string::npos)
      << wrong.err;
  EXPECT_NE(wrong.err.find("fix: "), std::string::npos) << wrong.err;
}

TEST(CanCli, HwCheckPingsEachDeviceOnItsOwnBus) {
  const std::string emu_out = rg::testing::test_temp_path(".emu"),
                    emu_pid = rg::testing::test_temp_path(".pid");
  const std::string board_bus = "udp:127.0.0.1:" + std::to_string(free_port());
  const std::string arm_bus = start_emulator(emu_out, emu_pid, board_bus);
  ASSERT_FALSE(arm_bus.empty()) << rg::testing::slurp(emu_out);
  const std::string check = "hw-check --scenario " + kScenario + lab_drives() + " --backend=can";
  const Result ok = run_cli(check + " --transport " + arm_bus + " --board-transport " + board_bus);
  // the buses swapped: no drive on the board's; the board's bus left out: no board on the arm's
  const Result swapped =
      run_cli(check + " --transport " + board_bus + " --board-transport " + arm_bus);
  const Result one_bus = run_cli(check + " --transport " + arm_bus);
  stop_emulator(emu_pid);
  EXPECT_EQ(ok.code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("buses: the drives on " + arm_bus + ", the gripper board on " + board_bus),
            std::string::npos)
      << ok.out;
  EXPECT_NE(ok.out.find("every device agrees"), std::string::npos) << ok.out;
  EXPECT_EQ(swapped.code, 2) << swapped.out << swapped.err;
  EXPECT_EQ(swapped.err.find('\n'), swapped.err.size() - 1) << swapped.err;  // one line
  // the wrong-bus finding explains the silent drives, so it is the line (hw/README.md)
  EXPECT_NE(swapped.err.find("the buses are joined or swapped; fix: "), std::string::npos)
      << swapped.err;
  EXPECT_EQ(one_bus.code, 2) << one_bus.out << one_bus.err;
  // no board on that bus hears the mode frame: silent, and the fix says why it may be
  EXPECT_NE(one_bus.err.find("gripper board (CAN id 1) sent no state frame (ids 1, 2) within "),
            std::string::npos)
      << one_bus.err;
  EXPECT_NE(one_bus.err.find("streams only after the mode frame"), std::string::npos)
      << one_bus.err;
  EXPECT_EQ(one_bus.err.find("flash"), std::string::npos) << one_bus.err;
  // what the emulator saw of the checks that talked to the wrong bus: its summary, printed once
  // Ctrl-C has reached it
  std::string summary;
  for (int i = 0; i < 100 && summary.find("emulator: ") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    summary = rg::testing::slurp(emu_out);
  }
  EXPECT_NE(summary.find("frames for a device of the other bus, ignored"), std::string::npos)
      << summary;
}

TEST(CanCli, BadBoardBusOptionsAreOneLineAndExitCode2) {
  for (const char* bad : {"--board-transport tcp:1.2.3.4:5", "--board-transport udp:127.0.0.1:0",
                          "--board-transport udp:127.0.0.1:5001 --board-iface can1"}) {
    const Result r = run_cli("hw-check --scenario " + kScenario + lab_drives() +
                             " --backend=can --transport udp:127.0.0.1:5000 " + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
    EXPECT_NE(r.err.find("--board-"), std::string::npos) << bad << ": " << r.err;
  }
  const Result sim = run_cli("run --scenario " + kScenario + " --board-iface can1");
  EXPECT_EQ(sim.code, 2);
  EXPECT_NE(sim.err.find("--board-iface: only with --backend=can"), std::string::npos) << sim.err;
}

}  // namespace
