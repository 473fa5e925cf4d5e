// `reflexgrasp emulate` and `reflexgrasp run --backend=can` as two processes over UDP, and the
// one-line errors of a missing bus.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "hw/mit_motor_codec.h"
#include "hw/udp_transport.h"
#include "support/cli_runner.h"

namespace {

using rg::testing::run_cli;
using Result = rg::testing::CliResult;

const std::string kScenario = std::string(RG_SOURCE_DIR) + "/scenarios/table_cup.yaml";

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
                          "--corrupt-replies -0.1", "--board-silent-after -1"}) {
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
  const Result r = run_cli("run --scenario " + kScenario +
                           " --backend=can --transport udp:127.0.0.1:" + std::to_string(port));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("emulate"), std::string::npos) << r.err;
}

TEST(CanCli, RunAgainstTheEmulatorInAnotherProcess) {
  int port = 0;
  {
    rg::hw::UdpTransport probe("127.0.0.1", 0, rg::hw::UdpTransport::Role::kBind);
    port = probe.local_port();
  }
  const std::string bus = "udp:127.0.0.1:" + std::to_string(port);
  const std::string emu_out = rg::testing::test_temp_path(".emu"),
                    emu_pid = rg::testing::test_temp_path(".pid");
  // the emulator serves for a bounded time, so a failed run cannot leave it behind
  const std::string emulate = std::string(RG_CLI_PATH) + " emulate --scenario " + kScenario +
                              " --transport " + bus + " --duration 20 >" + emu_out +
                              " 2>&1 & echo $! >" + emu_pid;
  ASSERT_EQ(std::system(emulate.c_str()), 0);
  // wait until it answers a ping (an exit-motor-mode frame to j1: harmless)
  {
    rg::hw::UdpTransport ping("127.0.0.1", port, rg::hw::UdpTransport::Role::kConnect);
    rg::hw::RxFrame rx;
    bool answered = false;
    for (int i = 0; i < 200 && !answered; ++i) {
      // until it has bound the port, the ping comes back as "connection refused"
      ping.send(rg::hw::encode_motor_special(1, rg::hw::MotorFrameKind::kExit));
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      answered = ping.receive(rx) == rg::hw::RxResult::kFrame;
    }
    ASSERT_TRUE(answered) << rg::testing::slurp(emu_out);
  }
  // the emulator is not a real-time process: on a loaded test machine its replies can be late
  const Result r = run_cli("run --scenario " + kScenario + " --backend=can --transport " + bus +
                           " --realtime=ignore --watchdog-ms 500 --set task.time_limit=0.6");
  // Ctrl-C for the emulator (by its pid): it prints its summary and exits
  std::system(("kill -INT $(cat " + emu_pid + ")").c_str());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("loop: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("jitter p99"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 rejected"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stop: deactivated"), std::string::npos) << r.out;
}

}  // namespace
