#include "core/control_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.h"
#include "support/allocation_counter.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

// A backend whose clock advances one tick per write; it fails the read or write it is told to.
class ScriptedBackend final : public Backend {
 public:
  void configure() override {}
  void activate() override {}
  void deactivate() override {}
  Status read(RobotState& state, SensorFrame& sensors) override {
    calls.push_back('r');
    state.time = time_;
    sensors.timestamp = time_;
    return ++reads == fail_read ? Status::kError : Status::kOk;
  }
  Status write(const JointCommand& command) override {
    calls.push_back('w');
    last_q = command.arm[0].q_des;
    time_ += 0.001;
    return ++writes == fail_write ? Status::kError : Status::kOk;
  }
  double now() const override { return time_; }

  std::string calls;
  int reads = 0, writes = 0, fail_read = -1, fail_write = -1;
  double last_q = 0.0;

 private:
  double time_ = 0.0;
};

// Commands q_des = the state's time, so every record says which tick it came from.
class EchoController final : public Controller {
 public:
  explicit EchoController(std::string* calls) : calls_(calls) {}
  JointCommand update(const RobotState& state, const SensorFrame&, const Goal&) override {
    if (calls_) calls_->push_back('u');
    JointCommand c;
    c.arm[0].q_des = state.time;
    return c;
  }

 private:
  std::string* calls_;
};

TEST(ControlLoop, EveryTickReadsUpdatesThenWritesUntilTheStopHook) {
  ScriptedBackend backend;
  EchoController controller(&backend.calls);
  NoPacing pacing;
  ControlLoop loop(backend, controller, pacing);
  LoopHooks hooks;
  hooks.stop = [](const RobotState& s, const SensorFrame&) { return s.time >= 0.0025; };
  hooks.observe = [&](const RobotState&, const SensorFrame&, const JointCommand&) {
    backend.calls.push_back('o');
  };
  RobotState state;
  SensorFrame sensors;
  const LoopEnd end = loop.run(Goal{}, state, sensors, hooks);
  EXPECT_EQ(end.status, Status::kOk);
  EXPECT_EQ(end.ticks, 3u);
  EXPECT_EQ(backend.calls, "ruowruowruowr");
  EXPECT_NEAR(state.time, 0.003, 1e-12);
}

TEST(ControlLoop, AFreshStateSkipsTheFirstRead) {
  ScriptedBackend backend;
  EchoController controller(&backend.calls);
  NoPacing pacing;
  ControlLoop loop(backend, controller, pacing);
  LoopHooks hooks;
  int ticks = 0;
  hooks.stop = [&](const RobotState&, const SensorFrame&) { return ticks++ == 1; };
  RobotState state;
  SensorFrame sensors;
  loop.run(Goal{}, state, sensors, hooks, LoopStart::kStateFresh);
  EXPECT_EQ(backend.calls, "uwr");
}

TEST(ControlLoop, AFailedWriteOrReadEndsTheRunWithItsStatus) {
  for (bool write_fails : {false, true}) {
    ScriptedBackend backend;
    (write_fails ? backend.fail_write : backend.fail_read) = 3;
    EchoController controller(nullptr);
    NoPacing pacing;
    ControlLoop loop(backend, controller, pacing);
    RobotState state;
    SensorFrame sensors;
    const LoopEnd end = loop.run(Goal{}, state, sensors, {});
    EXPECT_EQ(end.status, Status::kError);
    EXPECT_EQ(backend.calls, write_fails ? "rwrwrw" : "rwrwr");
  }
}

TEST(ControlLoop, TheRingKeepsTheLastTicksOldestFirstWithoutAllocating) {
  ScriptedBackend backend;
  backend.fail_read = 11;     // ten ticks written, then the eleventh read fails
  backend.calls.reserve(64);  // the script's own log must not count
  EchoController controller(nullptr);
  NoPacing pacing;
  ControlLoop loop(backend, controller, pacing, 4);
  RobotState state;
  SensorFrame sensors;
  LoopEnd end;
  {
    test::CountAllocations count;
    end = loop.run(Goal{}, state, sensors, {});
    EXPECT_EQ(count.count(), 0);
  }
  EXPECT_EQ(end.status, Status::kError);
  ASSERT_EQ(loop.records().size(), 4);
  for (int i = 0; i < 4; ++i) {
    const LoopRecord& r = loop.records()[i];
    EXPECT_NEAR(r.state.time, 0.006 + 0.001 * i, 1e-12) << i;
    EXPECT_EQ(r.command.arm[0].q_des, r.state.time) << i;
    EXPECT_EQ(r.sensors.timestamp, r.state.time) << i;
  }
}

TEST(LoopRecordRing, WritesAHeaderAndOneRowPerRecord) {
  LoopRecordRing ring(3);
  for (int i = 0; i < 5; ++i) {
    RobotState s;
    s.time = i;
    JointCommand c;
    c.finger[7].kd = 0.5;
    SensorFrame sensors;
    sensors.extras.present = true;
    sensors.extras.palm_fsr = {2748, 291};
    sensors.extras.palm_fsr_may_be_phalanx1 = true;
    ring.push(s, sensors, c);
  }
  const std::string path = rg::testing::test_root() + "/loop_records.csv";
  ring.write_csv(path);
  std::FILE* f = std::fopen(path.c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::vector<std::string> lines(1);
  for (int c; (c = std::fgetc(f)) != EOF;) {
    if (c == '\n') {
      lines.emplace_back();
    } else {
      lines.back() += static_cast<char>(c);
    }
  }
  std::fclose(f);
  ASSERT_EQ(lines.size(), 5u);  // header, three rows, the empty rest after the last newline
  auto columns = [](const std::string& line) {
    return static_cast<int>(std::count(line.begin(), line.end(), ',')) + 1;
  };
  EXPECT_EQ(lines[0].rfind("time,arm1_q", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("cmd_finger7_tau_ff"), std::string::npos);
  // the board's raw extras are in the records (SensorExtras), -1 where nothing was sent
  EXPECT_NE(
      lines[0].find(",extras_present,palm_fsr1,palm_fsr2,palm_fsr_may_be_phalanx1,phalanx1_tof"),
      std::string::npos);
  EXPECT_NE(lines[0].find("phalanx4_fsr2,cmd_arm1_q_des"), std::string::npos);
  EXPECT_NE(lines[1].find(",1,2748,291,1,-1,-1,-1,"), std::string::npos) << lines[1];
  for (int i = 1; i <= 3; ++i) EXPECT_EQ(columns(lines[i]), columns(lines[0])) << i;
  EXPECT_EQ(lines[1].rfind("2,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[3].rfind("4,", 0), 0u) << lines[3];
}

TEST(LoopRecordRing, AnUnwritablePathIsAnIoErrorNamingIt) {
  LoopRecordRing ring(1);
  try {
    ring.write_csv("/nonexistent-dir/records.csv");
    FAIL() << "write_csv should have thrown";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/records.csv"), std::string::npos);
  }
}

// A clock the test advances: sleeping jumps to the deadline, work takes what the test says.
struct FakeClock {
  double t = 100.0;
  std::vector<double> sleeps;
  LoopClock clock() {
    return {[this] { return t; },
            [this](double until) {
              sleeps.push_back(until);
              if (until > t) t = until;
            }};
  }
};

TEST(DeadlinePacing, TicksOnAbsoluteDeadlinesAndCountsOverruns) {
  FakeClock fake;
  DeadlinePacing pacing(0.001, fake.clock());
  pacing.wait();  // the first tick starts at once
  EXPECT_TRUE(fake.sleeps.empty());
  fake.t += 0.0004;  // a short cycle: sleeps to the deadline, not for a period
  pacing.wait();
  ASSERT_EQ(fake.sleeps.size(), 1u);
  EXPECT_NEAR(fake.sleeps[0], 100.001, 1e-12);
  EXPECT_EQ(pacing.overruns(), 0u);
  fake.t += 0.0005;
  pacing.wait();
  EXPECT_NEAR(fake.t, 100.002, 1e-12);  // the schedule did not drift by the work's time
  fake.t += 0.0035;  // a stall: counted, and a fresh schedule instead of catch-up ticks
  pacing.wait();
  EXPECT_EQ(pacing.overruns(), 1u);
  const double after_stall = fake.t;
  pacing.wait();
  EXPECT_NEAR(fake.t, after_stall + 0.001, 1e-12);
  EXPECT_EQ(pacing.ticks(), 5u);
}

}  // namespace
}  // namespace rg
