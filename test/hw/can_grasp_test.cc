// Issue 5's end-to-end test: the reflex controller (`full`) grasps over UDP on 127.0.0.1, through
// the CAN backend, against the emulator served by a thread, hardware-in-the-loop style; the
// emulator's simulation is the judge (lifted, then set down standing at the place location). Once
// with one bus for the drives and the board, once with each on its own, as on the robot.
// What the controller does over the wire is the test, not how fast this machine is: the emulator
// and the backend run in lockstep on one simulated clock (support/sim_clock.h), so a loaded
// machine cannot make a reply late (issue 31: "watchdog: motor j1 sent no reply for 253.5 ms"
// under ASan on two busy cores).

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "hw/can_backend.h"
#include "hw/can_run.h"
#include "hw/emulator.h"
#include "hw/socket_io.h"
#include "hw/udp_transport.h"
#include "scenario/scenario_loader.h"
#include "support/emulated_robot.h"
#include "support/sim_clock.h"
#include "trial/grasp_run.h"

namespace rg::hw {
namespace {

double tilt(const Pose3& p) {
  const auto& q = p.quat;
  return std::acos(std::clamp(1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]), -1.0, 1.0));
}

void expect_grasp(bool two_buses) {
  const Scenario s = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml",
                                   {"controller.kind=full", "object.offset=[0, 0]"});
  CanConfig config = testing::test_config(s);
  rg::testing::SimClock clock;  // before anything reads the time
  std::optional<rg::testing::SimClock::Participant> me(std::in_place, clock);
  // the default drive set-up widens each drive's kd field to carry the scenario's arm damping
  UdpTransport robot_bus("127.0.0.1", 0, UdpTransport::Role::kBind);
  UdpTransport robot_board_bus("127.0.0.1", 0, UdpTransport::Role::kBind);
  Emulator emulator(s, config, robot_bus, two_buses ? robot_board_bus : robot_bus);
  const Pose3 start = emulator.sim().body_pose("object");
  ASSERT_NEAR(start.pos[0], s.task.target_xy[0], 1e-6);
  ASSERT_NEAR(start.pos[1], s.task.target_xy[1], 1e-6);

  // the serving thread owns the simulation; its stop check is where it is safe to look at it
  std::atomic<bool> stop{false};
  double peak_z = start.pos[2];
  // this thread cannot see the controller's phase: the release is where the fingers last touch
  // the cup after carrying it (the hand opens, then withdraws)
  bool carried = false;
  std::optional<Pose3> last_touch;
  Status served = Status::kOk;
  // the serving thread takes part from before it starts: this thread must not wait alone on
  // the clock (time would run on without the emulator)
  auto serving_part = std::make_unique<rg::testing::SimClock::Participant>(clock);
  std::thread serving([&, part = std::move(serving_part)]() mutable {
    served = emulator.serve([&] {
      const Pose3 p = emulator.sim().body_pose("object");
      peak_z = std::max(peak_z, p.pos[2]);
      if (emulator.sim().finger_object_contacts() > 0) {
        if (p.pos[2] > start.pos[2] + 0.03) carried = true;
        if (carried) last_touch = p;
      }
      return stop.load();
    });
    part.reset();
  });
  ReflexRunResult r;
  std::string report, transcript;  // for the failure messages
  {
    auto connect = [](const UdpTransport& to) {
      return std::make_unique<UdpTransport>("127.0.0.1", to.local_port(),
                                            UdpTransport::Role::kConnect);
    };
    CanBackend backend(connect(robot_bus), two_buses ? connect(robot_board_bus) : nullptr, config);
    std::FILE* log = std::tmpfile();
    DeadlinePacing pacing(1.0 / config.loop_hz, {monotonic_now, sleep_until});
    r = run_reflex_loop(backend, reflex_run_plan(s), pacing, log);
    std::rewind(log);
    for (int c; (c = std::fgetc(log)) != EOF;) transcript += static_cast<char>(c);
    std::fclose(log);
    report = backend.report();
    EXPECT_TRUE(backend.fault().empty()) << backend.fault() << "\n" << report;
    EXPECT_EQ(backend.wrong_bus_frames(), 0u) << report;
    if (two_buses) {
      // the board's bus carried traffic both ways (and, below, nothing for a drive)
      EXPECT_GT(backend.board_transport().stats().sent, 0u);
      EXPECT_GT(backend.board_transport().stats().received, 0u);
      EXPECT_NE(&backend.board_transport(), &backend.transport());
      EXPECT_NE(
          report.find("board bus udp:127.0.0.1:" + std::to_string(robot_board_bus.local_port())),
          std::string::npos)
          << report;
    }
  }
  stop = true;
  me.reset();  // the emulator's thread alone on the clock: it sees `stop` at its next wait
  serving.join();
  ASSERT_EQ(served, Status::kOk) << emulator.fault();

  const Pose3 end = emulator.sim().body_pose("object");
  SCOPED_TRACE(transcript + report);
  EXPECT_EQ(r.status.phase, GraspPhase::kDone) << to_string(r.status.phase);
  EXPECT_FALSE(r.timed_out);
  EXPECT_GT(peak_z, start.pos[2] + 0.03) << "never lifted";
  EXPECT_TRUE(carried) << "lifted, but not in the fingers";
  ASSERT_TRUE(last_touch.has_value());
  // let go on the table, not dropped from height, and not pushed away afterwards
  EXPECT_NEAR(last_touch->pos[2], start.pos[2], 0.01) << "let go above the table";
  EXPECT_LE(std::hypot(end.pos[0] - last_touch->pos[0], end.pos[1] - last_touch->pos[1]),
            s.task.set_down_tolerance)
      << "let go at (" << last_touch->pos[0] << ", " << last_touch->pos[1] << "), came to rest at ("
      << end.pos[0] << ", " << end.pos[1] << ")";
  EXPECT_NEAR(end.pos[2], start.pos[2], 0.01) << "not resting on the table";
  EXPECT_LT(tilt(end), s.task.upright_tolerance_deg * kDeg) << "not standing";
  EXPECT_EQ(emulator.decode_stats().rejected(), 0u) << emulator.summary();
  EXPECT_EQ(emulator.wrong_bus_frames(), 0u) << emulator.summary();
  // with two buses the emulator's board port carried the board and nothing else
  if (two_buses) {
    EXPECT_GT(robot_board_bus.stats().received, 0u);
    EXPECT_GT(robot_board_bus.stats().sent, 0u);
  }
}

TEST(CanGrasp, FullControllerGraspsOverUdpAgainstTheEmulator) { expect_grasp(false); }

TEST(CanGrasp, FullControllerGraspsWithTheArmAndTheBoardOnTwoBuses) { expect_grasp(true); }

}  // namespace
}  // namespace rg::hw
