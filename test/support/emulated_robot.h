#pragma once
// A CanBackend talking over UDP on 127.0.0.1 to an in-process Emulator served by a thread: the
// hardware-in-the-loop set-up of `reflexgrasp emulate` + `run --backend=can`, in one process.
// One UDP port carries the drives and the board, or (Buses::kTwo) each has its own, as on the
// robot.

#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "control/gravity_compensation.h"
#include "core/controller.h"
#include "core/loop_pacing.h"
#include "hw/can_backend.h"
#include "hw/emulator.h"
#include "hw/socket_io.h"
#include "hw/udp_transport.h"
#include "support/lab_drives.h"
#include "support/sim_clock.h"

namespace rg::hw::testing {

// Holds the arm where it started (scenario gains, gravity feed-forward) and closes the hand's
// flexion joints to `close_q` after `close_time`.
class HoldAndClose final : public Controller {
 public:
  HoldAndClose(const Scenario& s, double close_time = 0.1, double close_q = 0.6)
      : s_(s), close_time_(close_time), close_q_(close_q) {}

  JointCommand update(const RobotState& state, const SensorFrame&, const Goal&) override {
    if (!started_) {
      hold_ = state.arm_q;
      started_ = true;
    }
    JointCommand cmd;
    ArmVector q;
    for (int i = 0; i < kArmJoints; ++i) q[i] = state.arm_q[i];
    const ArmVector g = gravity_torques(geometry_.arm, q);
    for (int i = 0; i < kArmJoints; ++i) {
      cmd.arm[i] = {hold_[i], 0.0, s_.arm.kp[i], s_.arm.kd[i], g[i]};
    }
    const bool closing = state.time >= close_time_;
    for (int i = 0; i < kFingerJoints; ++i) {
      const bool abd = i % kFingerJointsPerFinger == kAbd;
      cmd.finger[i] = {(closing && !abd) ? close_q_ : 0.0, 0.0,
                       abd ? s_.finger.kp_abd : s_.finger.kp_flex, s_.finger.kd, 0.0};
    }
    return cmd;
  }

 private:
  Scenario s_;
  PlatformGeometry geometry_;
  double close_time_, close_q_;
  bool started_ = false;
  std::array<double, kArmJoints> hold_{};
};

// Timings generous enough for a loaded CI machine; tests that time the watchdog set their own.
inline CanConfig test_config(const Scenario& s) {
  const Scenario lab = rg::testing::with_lab_drives(s);
  CanConfig c =
      default_can_config(lab.hw, lab.rates.controller_hz, lab.sensors.contact_force_floor);
  c.watchdog_timeout = 0.25;
  c.answer_timeout = 0.5;
  c.damping_time = 0.03;
  // the board boots as eb563df does (silent until its mode frame, then its start-up), only
  // faster: the order is what every test exercises, not the 5 s
  c.gripper.mode_poll = 0.02;
  c.gripper.startup = 0.05;
  return c;
}

enum class Buses { kOne, kTwo };

class EmulatedRobot {
 public:
  // With `clock` (support/sim_clock.h, created before the robot) the emulator and this thread
  // run in lockstep on it: the constructing thread takes part while the robot lives.
  explicit EmulatedRobot(const CanConfig& config, const Scenario& s = Scenario{},
                         const EmulatorFaults& faults = {}, Buses buses = Buses::kOne,
                         rg::testing::SimClock* clock = nullptr)
      : clock_(clock),
        scenario_(s),
        config_(config),
        robot_bus_(bind_any()),
        robot_board_bus_(buses == Buses::kTwo ? bind_any() : nullptr),
        emulator_(s, config, *robot_bus_, robot_board_bus_ ? *robot_board_bus_ : *robot_bus_,
                  faults) {
    auto connect = [](const UdpTransport& to) {
      return std::make_unique<UdpTransport>("127.0.0.1", to.local_port(),
                                            UdpTransport::Role::kConnect);
    };
    if (clock_) caller_.emplace(*clock_);
    backend_ = std::make_unique<CanBackend>(
        connect(*robot_bus_), robot_board_bus_ ? connect(*robot_board_bus_) : nullptr, config);
    start();
  }
  ~EmulatedRobot() {
    backend_.reset();  // deactivates while the emulator still answers
    stop();
  }

  void start() {
    if (thread_.joinable()) return;
    stop_ = false;
    // a participant from before the thread starts (this thread must never wait alone on it)
    std::unique_ptr<rg::testing::SimClock::Participant> part;
    if (clock_) part = std::make_unique<rg::testing::SimClock::Participant>(*clock_);
    thread_ = std::thread([this, part = std::move(part)]() mutable {
      status_ = emulator_.serve([this] { return stop_.load(); });
      part.reset();
    });
  }
  // Joins the serving thread; the emulator answers what was pending first.
  void stop() {
    stop_ = true;
    if (!thread_.joinable()) return;
    caller_.reset();  // alone on the clock, the emulator's thread reaches its stop check
    thread_.join();
    if (clock_) caller_.emplace(*clock_);
  }
  // Closes the robot's socket (a dead peer); only while stopped.
  void unplug() { robot_bus_.reset(); }
  // The robot's side of the drives' and the board's bus (the same with Buses::kOne); for
  // sending as the robot only while stopped.
  UdpTransport& robot_arm_bus() { return *robot_bus_; }
  UdpTransport& robot_board_bus() { return robot_board_bus_ ? *robot_board_bus_ : *robot_bus_; }

  CanBackend& backend() { return *backend_; }
  // The backend's read() paced at config.loop_hz, as the control loop paces it (the backend
  // itself does not wait).
  Status read(RobotState& state, SensorFrame& sensors) {
    pacing_.wait();
    return backend_->read(state, sensors);
  }
  Emulator& emulator() { return emulator_; }
  const Scenario& scenario() const { return scenario_; }
  const CanConfig& config() const { return config_; }

 private:
  rg::testing::SimClock* clock_;
  std::optional<rg::testing::SimClock::Participant> caller_;
  Scenario scenario_;
  CanConfig config_;
  static std::unique_ptr<UdpTransport> bind_any() {
    return std::make_unique<UdpTransport>("127.0.0.1", 0, UdpTransport::Role::kBind);
  }

  std::unique_ptr<UdpTransport> robot_bus_, robot_board_bus_;
  Emulator emulator_;
  std::unique_ptr<CanBackend> backend_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  Status status_ = Status::kOk;
  DeadlinePacing pacing_{1.0 / config_.loop_hz, {monotonic_now, sleep_until}};
};

}  // namespace rg::hw::testing
