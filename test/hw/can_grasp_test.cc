// Issue 5's end-to-end test: the reflex controller (`full`) grasps over UDP on 127.0.0.1, through
// the CAN backend, against the emulator served by a thread, hardware-in-the-loop style; the
// emulator's simulation is the judge (lifted, then set down standing at the place location).

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "emulated_robot.h"
#include "hw/can_backend.h"
#include "hw/can_run.h"
#include "hw/emulator.h"
#include "hw/udp_transport.h"
#include "scenario/scenario_loader.h"

namespace rg::hw {
namespace {

double tilt(const Pose3& p) {
  const auto& q = p.quat;
  return std::acos(std::clamp(1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]), -1.0, 1.0));
}

TEST(CanGrasp, FullControllerGraspsOverUdpAgainstTheEmulator) {
  const Scenario s = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml",
                                   {"controller.kind=full", "object.offset=[0, 0]"});
  CanConfig config = testing::test_config(s);
  // the default drive set-up widens each drive's kd field to carry the scenario's arm damping
  UdpTransport robot_bus("127.0.0.1", 0, UdpTransport::Role::kBind);
  Emulator emulator(s, config, robot_bus);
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
  std::thread serving([&] {
    served = emulator.serve([&] {
      const Pose3 p = emulator.sim().body_pose("object");
      peak_z = std::max(peak_z, p.pos[2]);
      if (emulator.sim().finger_object_contacts() > 0) {
        if (p.pos[2] > start.pos[2] + 0.03) carried = true;
        if (carried) last_touch = p;
      }
      return stop.load();
    });
  });
  ReflexRunResult r;
  std::string report, transcript;  // for the failure messages
  {
    CanBackend backend(std::make_unique<UdpTransport>("127.0.0.1", robot_bus.local_port(),
                                                      UdpTransport::Role::kConnect),
                       config);
    std::FILE* log = std::tmpfile();
    r = run_reflex_loop(backend, s, log);
    std::rewind(log);
    for (int c; (c = std::fgetc(log)) != EOF;) transcript += static_cast<char>(c);
    std::fclose(log);
    report = backend.report();
    EXPECT_TRUE(backend.fault().empty()) << backend.fault() << "\n" << report;
  }
  stop = true;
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
}

}  // namespace
}  // namespace rg::hw
