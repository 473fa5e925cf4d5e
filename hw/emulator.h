#pragma once
// The robot's side of both protocols, backed by the MuJoCo simulation: it answers as the seven
// MIT drives and the gripper board would (same frames, same quantization; a drive answers every
// frame, the board sends its state on its timer), so `reflexgrasp run --backend=can` can be run
// hardware-in-the-loop style.
//
// Physics runs in real time (one physics step per model timestep of wall time, the drives' PD at
// the scenario's arm/finger rates) while any device is in motor mode, and pauses while all are
// off, as the real arm rests on its stops before power-on. A drive that is off applies no torque;
// entering motor mode starts it limp (a zero command) until its first command, as the firmware
// does. A simulation fault (a MuJoCo warning) ends serving, so the controller's watchdog trips.
//
// The drives answer on the arm's bus, the board on its own (or on the arm's, when one transport
// carries both, told apart by the frame format); with two buses a frame for a device of the
// other bus is counted (wrong_bus_frames()) and ignored.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "core/robot_state.h"
#include "core/sensor_frame.h"
#include "hw/bus_pair.h"
#include "hw/transport.h"
#include "hw/watchdog.h"
#include "sim/scene_builder.h"
#include "sim/sim_backend.h"
#include "wire/can_config.h"

namespace rg::hw {

inline constexpr double kServeForever = std::numeric_limits<double>::infinity();

// What one emulated drive went through (for tests and the summary).
struct EmulatedDrive {
  bool enabled = false;
  MotorCommand command;             // the latched command [motor units]
  bool damped_before_exit = false;  // the command before the last exit had kp = 0 and kd > 0
  int enters = 0, exits = 0, commands = 0;
  JointReading replied;  // the exact joint state behind the last reply
  // 08bfade's reply fields (foc.c, can_tx_rx): the largest i_q*KT*GR since the last command frame
  // [N m, motor side] and v_max - v_ref [V]; both 0 from power-up until motor mode
  double peak_torque = 0.0, voltage_margin = 0.0;
};

// eb563df from power-up (dxl_control.cpp dxl_main): silent until a mode frame, then deaf during
// its Dynamixel start-up, then streaming on its state timer.
enum class BoardBoot { kWaitingForMode, kStartingUp, kStreaming };

struct EmulatedBoard {
  BoardBoot boot = BoardBoot::kWaitingForMode;
  double streaming_since = std::numeric_limits<double>::quiet_NaN();  // [s] monotonic
  int ignored_in_startup = 0;  // frames that arrived while it set up its Dynamixels
  bool enabled = false;        // current control selected (mode frame FC)
  GripperCommand command{};
  JointTarget wrist;
  // eb563df has no disable: the controller's stop is an all-zero (limp) command
  bool damped_before_disable = false;  // every joint kp = 0, kd > 0 before the last limp command
  int enables = 0, disables = 0, commands = 0;
  GripperJoints replied;           // the exact joint state behind the last joint-state frame
  GripperSensors replied_sensors;  // the exact sensors behind the last sensor frame
  int state_frames = 0;
};

// Hardware-side faults the emulator injects into its replies (`reflexgrasp emulate --fault-...`),
// from `after` [s] of simulated time on (the simulation runs in real time while a device is in
// motor mode, so that is about the time since power-on). Draws are seeded.
struct EmulatorFaults {
  double after = 0.0;
  double drop_replies = 0.0;     // fraction of replies (every device) never sent
  double corrupt_replies = 0.0;  // fraction of replies sent corrupted (the receiver's CRC fails)
  int wrong_id_drive = -1;       // drive index 0..6 whose replies name `wrong_id` instead
  std::uint32_t wrong_id = 0;
  double board_silent_after = kServeForever;  // [s] simulated: the gripper board goes silent
  std::uint64_t seed = 1;
};

class Emulator {
  static std::array<double, kDevices> nan_array() {
    std::array<double, kDevices> a;
    a.fill(std::numeric_limits<double>::quiet_NaN());
    return a;
  }

 public:
  // Builds the scenario's scene with the arm at its home pose and the object placed. The config
  // must be the controller's (ids, ranges, transmissions). The transports must outlive the
  // emulator; `transport` carries the drives and the board.
  Emulator(const Scenario& scenario, const CanConfig& config, Transport& transport,
           const EmulatorFaults& faults = {});
  // The drives on `arm_bus`, the board on `board_bus` (the same object: one bus).
  Emulator(const Scenario& scenario, const CanConfig& config, Transport& arm_bus,
           Transport& board_bus, const EmulatorFaults& faults = {});

  // Serves in real time until `should_stop()` or `duration` [s] of wall time, then answers the
  // frames still pending. kError on a simulation fault (fault()). May be called again.
  Status serve(const std::function<bool()>& should_stop, double duration = kServeForever);

  // A muted device (0..6 drives, 7 the gripper board) still obeys frames but never answers.
  // Thread-safe.
  void set_muted(int device, bool muted) { muted_[device].store(muted); }

  // Inspection, while serve() is not running.
  const EmulatedDrive& drive(int i) const { return drives_[i]; }
  const EmulatedBoard& board() const { return board_; }
  const SimBackend& sim() const { return *sim_; }
  const RobotState& state() const { return state_; }
  const DecodeStats& decode_stats() const { return decode_; }
  // Frames for a device of the other bus (two buses only), ignored.
  std::uint64_t wrong_bus_frames() const { return wrong_bus_; }
  const std::string& fault() const { return fault_; }
  // [s] monotonic_now() of the first reply from `device` a fault acted on (dropped, corrupted,
  // misnamed, silenced), and of its last reply sent clean before that; NaN if none.
  double fault_began(int device) const { return fault_began_[device]; }
  double last_clean_reply(int device) const { return last_clean_reply_[device]; }
  std::string summary() const;

 private:
  void handle(const CanFrame& f, const Transport& from);
  void handle_drive(int i, const CanFrame& f);
  void handle_board(const CanFrame& f);
  bool step();
  void reply_drive(int i);
  double motor_torque(int i) const;  // [N m] drive i's applied torque at its shaft
  void send_board_state();
  bool any_enabled() const;
  // Sends a reply through the injected faults (which may swallow or corrupt it).
  void send_reply(const CanFrame& frame, int device, bool misnamed = false);

  CanConfig config_;
  BusPair buses_;
  ModelPtr model_;
  std::unique_ptr<SimBackend> sim_;
  RobotState state_;
  SensorFrame sensors_;
  std::array<EmulatedDrive, kArmJoints> drives_;
  std::array<double, kArmJoints> zero_offset_{};  // [motor rad] set by the zero frame
  EmulatedBoard board_;
  GripperCommand last_pair_{};  // the last complete left + right command
  std::array<std::atomic<bool>, kDevices> muted_{};
  DecodeStats decode_;
  double next_state_ = 0.0;    // [s] monotonic: the board's next timer tick
  double boot_time_ = 0.0;     // [s] monotonic: the board's power-up (construction)
  double startup_done_ = 0.0;  // [s] monotonic: its start-up ends, its state timer starts
  // [s] monotonic: when the board next needs serving (a state tick, the end of its start-up)
  double next_board_event() const;
  std::uint64_t steps_ = 0, resyncs_ = 0, replies_ = 0, send_errors_ = 0, wrong_bus_ = 0;
  EmulatorFaults faults_;
  std::mt19937_64 fault_rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::uint64_t dropped_ = 0, corrupted_ = 0, misnamed_ = 0;
  std::array<double, kDevices> fault_began_ = nan_array(), last_clean_reply_ = nan_array();
  std::string fault_;
};

}  // namespace rg::hw
