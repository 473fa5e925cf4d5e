#pragma once
// The real robot behind rg::Backend: seven MIT drives (arm) and the gripper board on CAN, through
// any Transport (SocketCAN or UDP to the emulator): the drives on the arm's bus, the board on a
// bus of its own or, on a bench, on the arm's (hw/README.md "Buses and ids"). A frame of one
// bus's devices arriving on the other is counted and never used.
//
//   configure()  refuses a drive whose configuration is missing (check_can_config), sets the
//                filters and checks that every device answers on its bus, in the firmware's
//                order: the board's limp command and mode frame first (eb563df streams only
//                after it and its Dynamixel start-up, waited for with a progress line), then
//                an exit-motor-mode ping per drive (a drive in its menu stays there, replies).
//   activate()   enters motor mode on j1..j7 in order, each verified by its reply and by a
//                position inside the joint's limits, then selects the board's current control.
//   read()       drains the replies, runs the watchdog and builds RobotState / SensorFrame; the
//                caller paces the calls (core/control_loop.h: DeadlinePacing at config.loop_hz).
//   write()      rejects non-finite commands, clamps to the limits, sends one frame per device.
//   deactivate() damping (kp = 0, kd > 0) for config.damping_time, then exit motor mode.
//
// The same safe stop runs on Ctrl-C (kStop), on a watchdog trip, a bus-off, a send error or a
// non-finite command (kError, fault() says which device or joint). Loop calls never throw.

#include <array>
#include <functional>
#include <memory>
#include <string>

#include "control/platform_geometry.h"
#include "core/backend.h"
#include "hw/bus_pair.h"
#include "hw/command_limiter.h"
#include "hw/loop_stats.h"
#include "hw/reply_matcher.h"
#include "hw/transport.h"
#include "hw/watchdog.h"
#include "wire/can_config.h"
#include "wire/decode_stats.h"

namespace rg::hw {

class CanBackend final : public Backend {
 public:
  // One transport carries the drives and the board.
  CanBackend(std::unique_ptr<Transport> transport, const CanConfig& config,
             const PlatformGeometry& geometry = {});
  // The drives on `arm_bus`, the board on `board_bus` (null: on the arm's).
  CanBackend(std::unique_ptr<Transport> arm_bus, std::unique_ptr<Transport> board_bus,
             const CanConfig& config, const PlatformGeometry& geometry = {});
  ~CanBackend() override;  // deactivates
  CanBackend(const CanBackend&) = delete;
  CanBackend& operator=(const CanBackend&) = delete;

  void configure() override;
  void activate() override;
  void deactivate() override;
  Status read(RobotState& state, SensorFrame& sensors) override;
  Status write(const JointCommand& command) override;
  double now() const override;  // [s] monotonic, zero at activation

  bool active() const { return phase_ == Phase::kActive; }
  const std::string& fault() const { return fault_; }  // empty unless a fault stopped the robot
  const std::string& stop_reason() const { return stop_reason_; }
  const LoopStats& loop_stats() const { return stats_; }
  const DecodeStats& decode_stats() const { return decode_; }
  const Transport& transport() const { return *buses_.arm; }  // the arm's bus
  const Transport& board_transport() const { return *buses_.board; }
  const BusPair& buses() const { return buses_; }
  // Frames of the other bus's devices (a board frame on the arm's bus, a drive reply on the
  // board's), counted and dropped; always 0 with one bus.
  std::uint64_t wrong_bus_frames() const { return wrong_bus_; }
  std::uint64_t clamped_fields() const { return clamped_; }
  const ClampCounts& clamped_by_kind() const { return clamped_by_kind_; }
  // Since activation: replies that never came (per device) and replies from the wrong motor.
  const std::array<std::uint64_t, kDevices>& missing_replies() const { return replies_.missing(); }
  std::uint64_t wrong_motor_replies() const { return replies_.wrong_motor(); }
  // Fields that wrapped past their range end: a drive's position or torque stops the robot, a
  // board torque is counted (it measures past its field in a firm grasp, hw/README.md).
  struct WrapCounts {
    std::uint64_t position = 0, drive_torque = 0, board_torque = 0;
    std::uint64_t total() const { return position + drive_torque + board_torque; }
  };
  const WrapCounts& wraps() const { return wraps_; }
  // The last reply of drive `i` as it came (08bfade: its peak torque and voltage margin).
  const MotorReply& drive_reply(int i) const { return drive_replies_[i]; }
  // The end-of-run report: loop period and jitter, bus and frame counts, why the robot stopped.
  std::string report() const;
  // Where configure() says what it waits for (the board's start-up); none by default.
  void set_progress(std::function<void(const std::string&)> progress) {
    progress_ = std::move(progress);
  }

 private:
  enum class Phase { kIdle, kConfigured, kActive, kStopped };

  // Drains both buses; the bus that failed, or null.
  const Transport* drain();
  void handle(const RxFrame& rx, const Transport& from);
  bool on_wrong_bus(const CanFrame& f, const Transport& from, bool drive_frame, bool board_frame);
  void handle_drive_reply(const RxFrame& rx);
  void check_wraps(int motor, const MotorReply& reply, const MotorConfig& m);
  // In the loop the drives' replies are matched to the requests (hw/reply_matcher.h).
  void match_replies();
  // A board joint torque that jumped by more than half its field wrapped: counted.
  void count_board_torque_wraps(const GripperJoints& s);
  // what a matched reply does: the drive's state, its last reply time, the watchdog
  auto use_reply() {
    return [this](int motor, const MotorReply& reply, double stamp) {
      arm_[motor] = reply_to_joint(reply, config_.motors[motor]);
      last_reply_[motor] = stamp;
      watchdog_.feed(motor, stamp);
    };
  }
  std::string fault_context(int silent) const;
  // Drains until `device` has replied after `since` (the board: a joint-state and a sensor frame).
  bool await_reply(int device, double since, double timeout);
  // The board after its mode frame (sent at `since`): a progress line when it is not streaming
  // at once, then up to board_startup_timeout() for its start-up.
  bool await_board(double since);
  // "; N frame(s) of a device of the other bus were heard ...: the buses are joined or swapped"
  std::string wrong_bus_text() const;
  // the parts of report(): the buses and frames, the clamped fields, the missing replies ("" when
  // none is missing)
  std::string report_frames() const;
  std::string report_clamps() const;
  std::string report_replies() const;
  void send_gripper(const GripperCommand& g, const JointTarget& wrist);
  void send_config(const CanFrame& f, int device);
  void send_damping();
  void send_exit();
  void safe_stop(const std::string& reason, bool fault);
  Status stopped() const { return fault_.empty() ? Status::kStop : Status::kError; }
  [[noreturn]] void fail_activation(int device, const std::string& why);

  std::function<void(const std::string&)> progress_;
  std::unique_ptr<Transport> arm_bus_, board_bus_;  // board_bus_ null: the arm's carries both
  BusPair buses_;
  CanConfig config_;
  PlatformGeometry geometry_;
  CommandLimiter limiter_;
  Watchdog watchdog_;
  LoopStats stats_;
  DecodeStats decode_;
  Phase phase_ = Phase::kIdle;
  double epoch_ = 0.0, period_ = 0.0;
  bool signal_installed_ = false;
  std::array<JointReading, kArmJoints> arm_{};
  std::array<double, kDevices> last_reply_{};  // [s] monotonic
  GripperJoints gripper_{};
  GripperSensors gripper_sensors_{};
  double sensors_stamp_ = -1.0;  // [s] monotonic, of the last sensor frame
  // the last reply's position per drive [motor rad]: a jump of more than half the range is a wrap
  std::array<double, kArmJoints> last_p_{};
  std::array<bool, kArmJoints> have_p_{};
  // the last reply's torque field per drive [N m] (NaN: none yet), and whether the board has sent
  // a joint state since configure(): jumps of more than half a field are wraps
  std::array<double, kArmJoints> last_t_{};
  bool have_board_ = false;
  WrapCounts wraps_;
  std::uint64_t special_guarded_ = 0;  // commands whose kd was lowered a code (mit_motor_codec.h)
  std::array<MotorReply, kArmJoints> drive_replies_{};
  std::string pending_fault_;  // found while draining, acted on by read()
  std::string fault_, stop_reason_;
  std::uint64_t clamped_ = 0;
  std::array<std::uint64_t, kCommandJoints> clamped_by_joint_{};
  ClampCounts clamped_by_kind_;
  int unconfirmed_exits_ = 0;

  ReplyMatcher replies_;
  std::uint64_t corrupt_at_activation_ = 0, malformed_at_activation_ = 0;
  std::uint64_t wrong_bus_ = 0, wrong_bus_at_activation_ = 0;
  std::string last_wrong_bus_;  // "gripper board frame (id 1, FD) on the arm bus can0"
};

}  // namespace rg::hw
