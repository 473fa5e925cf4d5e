#include "hw/hw_check.h"

#include <cstdio>

#include "hw/socket_io.h"

namespace rg::hw {
namespace {

// With two buses: frames of a device heard on the other bus during the check.
struct Misrouted {
  int board_on_arm = 0, drives_on_board = 0;
};

bool misrouted(const BusPair& buses, const Transport& from, const CanFrame& f,
               const CanConfig& config, Misrouted& m) {
  if (buses.shared()) return false;
  const BoardIds& ids = config.gripper.ids;
  if (&from == buses.arm && (f.id == ids.joint_state || f.id == ids.sensors)) {
    ++m.board_on_arm;
    return true;
  }
  if (&from == buses.board && f.id == config.master_id) {
    ++m.drives_on_board;
    return true;
  }
  return false;
}

// Drains both buses until `pred(frame)` holds for a frame received on `on`, or `timeout` passes;
// its length, or -1. A frame of a device of the other bus is counted in `m`, never matched.
template <class Pred>
int await_frame(const BusPair& buses, const Transport& on, double timeout, Pred pred, CanFrame& out,
                const CanConfig& config, Misrouted& m) {
  const double deadline = monotonic_now() + timeout;
  RxFrame rx;
  for (;;) {
    int len = -1;
    buses.for_each([&](Transport& bus) {
      while (len < 0 && bus.receive(rx) == RxResult::kFrame) {
        if (misrouted(buses, bus, rx.frame, config, m)) continue;
        if (&bus == &on && pred(rx.frame)) {
          out = rx.frame;
          len = rx.frame.len;
        }
      }
    });
    if (len >= 0) return len;
    const double left = deadline - monotonic_now();
    if (left <= 0) return -1;
    buses.wait(left);
  }
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f s", s);
  return buf;
}

// what a drive's reply says, for the report
std::string reply_text(const CanFrame& f, const MotorConfig& m) {
  MotorReply r;
  DecodeStats unused;
  std::string out = std::to_string(f.len) + "-byte reply";
  if (decode_motor_reply(f, f.id, motor_reply_id(f), m.ranges, r, unused) != DecodeResult::kOk) {
    return out;
  }
  char buf[200];
  // each field named for what this length carries (hw/README.md "MIT drive frames")
  if (f.len == 7) {
    std::snprintf(buf, sizeof(buf),
                  " (p %.3f rad, peak i_q*KT*GR since the last command %.2f N m, voltage margin "
                  "v_max - v_ref %.1f V)",
                  r.p, r.peak_torque, r.voltage_margin);
  } else {
    std::snprintf(buf, sizeof(buf), " (p %.3f rad, measured torque %.2f N m)", r.p, r.torque);
  }
  return out + buf;
}

// the sensor frame's raw bytes 26..45, for a look at each sensor before the first run
std::string extras_text(const GripperSensors& s) {
  char buf[320];
  std::snprintf(buf, sizeof(buf),
                "palm ToF %u mm, palm FSR %u %u (or phalanx 1's: eb563df writes those there), "
                "phalanx ToF %u %u %u %u mm, phalanx FSR 1 not sent (eb563df), 2: %u %u, 3: %u %u, "
                "4: %u %u",
                unsigned(s.palm_tof), unsigned(s.palm_fsr[0]), unsigned(s.palm_fsr[1]),
                unsigned(s.phalanx_tof[0]), unsigned(s.phalanx_tof[1]), unsigned(s.phalanx_tof[2]),
                unsigned(s.phalanx_tof[3]), unsigned(s.phalanx_fsr[1][0]),
                unsigned(s.phalanx_fsr[1][1]), unsigned(s.phalanx_fsr[2][0]),
                unsigned(s.phalanx_fsr[2][1]), unsigned(s.phalanx_fsr[3][0]),
                unsigned(s.phalanx_fsr[3][1]));
  return buf;
}

std::string range_text(Range r) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%g..%g", r.min, r.max);
  return buf;
}

// The check's stages, in the order the robot needs them: the buses, the board woken first, each
// drive pinged, the board's state frames awaited and judged, then the wiring (frames on the
// wrong bus). Each stage adds its report lines; the first mismatch found is the one to act on.
class HwCheck {
 public:
  HwCheck(const BusPair& buses, const CanConfig& config, const Progress& progress)
      : buses_(buses),
        config_(config),
        progress_(progress),
        ids_(config.gripper.ids),
        g_(config.gripper.ranges) {}

  HwCheckResult run() {
    open_buses();
    wake_board();
    for (int i = 0; i < kArmJoints; ++i) check_drive(i);
    const BoardFrames frames = await_board();
    report_board(frames);
    judge_board(frames);
    check_wiring();
    return r_;
  }

 private:
  // what the board sent after its mode frame
  struct BoardFrames {
    int joints = -1, sensors = -1;  // lengths, or -1: none
    bool joints_fd = false, sensors_fd = false;
    double joints_after = 0.0;  // [s] after the mode frame
    double startup_wait = 0.0;  // [s] how long it was given
    bool have_raw = false;
    GripperSensors raw;
  };

  void note(const std::string& m) {
    if (r_.mismatch.empty()) r_.mismatch = m;
  }

  void open_buses() {
    // both buses let the other's ids through, so a device on the wrong bus is heard
    buses_.for_each([&](Transport& bus) {
      bus.set_filter({config_.master_id, ids_.joint_state, ids_.sensors});
    });
    if (buses_.shared()) {
      r_.report += "bus " + buses_.arm->name() + ": the drives and the gripper board\n";
    } else {
      r_.report += "buses: the drives on " + buses_.arm->name() + ", the gripper board on " +
                   buses_.board->name() + "\n";
    }
  }

  // the board first, as the backend's configure(): eb563df is silent until a mode frame and then
  // sets up its Dynamixels for seconds (hw/README.md "Power-up"); the limp command before it is
  // what its joint PD starts with
  void wake_board() {
    board_since_ = monotonic_now();
    for (const CanFrame& c : encode_gripper_command(ids_, GripperCommand{}, JointTarget{}, g_)) {
      buses_.board->send(c);
    }
    buses_.board->send(encode_board_mode(ids_, BoardMode::kCurrentControl));
  }

  // exit-motor-mode: a harmless ping, a drive in its menu stays there and replies
  void check_drive(int i) {
    const MotorConfig& m = config_.motors[i];
    buses_.arm->send(encode_motor_special(m.id, MotorFrameKind::kExit));
    CanFrame f;
    const int len = await_frame(
        buses_, *buses_.arm, config_.answer_timeout,
        [&](const CanFrame& c) {
          return c.id == config_.master_id && motor_reply_id(c) == int(m.id);
        },
        f, config_, wrong_);
    const int want = reply_length(m.firmware);
    char line[400];
    std::snprintf(line, sizeof(line),
                  "%s: firmware %s (%d-byte replies), p %s rad, v %s rad/s, kp %s, kd %s, "
                  "t %s N m (reply %s; I_MAX %g A, KT %g N m/A, GR %g); seen: %s\n",
                  device_name(config_, i).c_str(), to_string(m.firmware), want,
                  range_text(m.ranges.p).c_str(), range_text(m.ranges.v).c_str(),
                  range_text(m.ranges.kp).c_str(), range_text(m.ranges.kd).c_str(),
                  range_text(m.ranges.t).c_str(), range_text(m.ranges.t_reply).c_str(),
                  m.flash.i_max, m.flash.kt, m.flash.gr,
                  len < 0 ? "no reply" : reply_text(f, m).c_str());
    r_.report += line;
    if (len < 0) {
      note(device_name(config_, i) + " did not answer within " +
           std::to_string(static_cast<int>(config_.answer_timeout * 1e3)) +
           " ms; fix: check its power, wiring and CAN id (hw/README.md \"Bring-up\")");
    } else if (len != want) {
      note(device_name(config_, i) + " replies with " + std::to_string(len) +
           " bytes but hw.drive_firmware names " + to_string(m.firmware) + " (" +
           std::to_string(want) + " bytes); fix: set j" + std::to_string(i + 1) +
           "'s version to the firmware it runs (6 bytes: 90061ee or 63b3d11, 7: 08bfade)");
    }
  }

  BoardFrames await_board() {
    BoardFrames b;
    CanFrame f;
    b.startup_wait = board_startup_timeout(config_);
    auto is_joints = [&](const CanFrame& c) { return c.id == ids_.joint_state; };
    b.joints =
        await_frame(buses_, *buses_.board, board_since_ + config_.answer_timeout - monotonic_now(),
                    is_joints, f, config_, wrong_);
    if (b.joints < 0) {
      if (progress_) {
        char buf[240];
        std::snprintf(buf, sizeof(buf),
                      "%s: waiting up to %.1f s for the gripper board's start-up (mode frame "
                      "sent; eb563df sets up its Dynamixels for about %.1f s before it streams)",
                      buses_.board->name().c_str(), b.startup_wait, config_.gripper.startup);
        progress_(buf);
      }
      b.joints = await_frame(buses_, *buses_.board, board_since_ + b.startup_wait - monotonic_now(),
                             is_joints, f, config_, wrong_);
    }
    b.joints_after = monotonic_now() - board_since_;
    b.joints_fd = b.joints >= 0 && f.fd();
    // the sensor frame follows the joint state on the same timer tick
    b.sensors = await_frame(
        buses_, *buses_.board, config_.answer_timeout + 2.0 / config_.gripper.state_hz,
        [&](const CanFrame& c) { return c.id == ids_.sensors; }, f, config_, wrong_);
    b.sensors_fd = b.sensors >= 0 && f.fd();
    DecodeStats unused;
    b.have_raw = b.sensors == kBoardFrameBytes && b.sensors_fd &&
                 decode_gripper_sensors(f, ids_, g_, b.raw, unused) == DecodeResult::kOk;
    return b;
  }

  void report_board(const BoardFrames& b) {
    const std::string joints =
        b.joints < 0 ? "none" : std::to_string(b.joints) + (b.joints_fd ? " FD" : "");
    const std::string sensors =
        b.sensors < 0 ? "none" : std::to_string(b.sensors) + (b.sensors_fd ? " FD" : "");
    const std::string streaming =
        b.joints < 0 ? ""
                     : " (streaming " + seconds_text(b.joints_after) + " after the mode frame)";
    char line[600];
    std::snprintf(line, sizeof(line),
                  "gripper board: firmware eb563df, commands on %u/%u, mode on %u, state on %u and "
                  "%u (FD, 48 bytes), p %s rad, v %s rad/s, kp %s, kd %s, t %s N m, wrist bus %s; "
                  "seen: joints %s, sensors %s%s\n",
                  unsigned(ids_.left_command), unsigned(ids_.right_command), unsigned(ids_.mode),
                  unsigned(ids_.joint_state), unsigned(ids_.sensors), range_text(g_.p).c_str(),
                  range_text(g_.v).c_str(), range_text(g_.kp).c_str(), range_text(g_.kd).c_str(),
                  range_text(g_.t).c_str(), config_.gripper.wrist_bus ? "on" : "off",
                  joints.c_str(), sensors.c_str(), streaming.c_str());
    r_.report += line;
    if (b.have_raw) r_.report += "gripper board sensors: " + extras_text(b.raw) + "\n";
  }

  void judge_board(const BoardFrames& b) {
    const std::string js = std::to_string(ids_.joint_state), ss = std::to_string(ids_.sensors);
    if (b.joints < 0 && b.sensors < 0) {
      note("gripper board (CAN id " + js + ") sent no state frame (ids " + js + ", " + ss +
           ") within " + seconds_text(b.startup_wait) + " of its mode frame (id " +
           std::to_string(ids_.mode) +
           "); fix: check its power, wiring and FD bit rates (1 and 5 Mbit/s), and that it runs "
           "eb563df, which streams only after the mode frame and its Dynamixel start-up "
           "(hw.board_startup; hw/README.md \"Bring-up\")");
    } else if (b.joints < 0 || b.sensors < 0) {
      note(std::string("gripper board sent ") +
           (b.joints < 0 ? "sensor frames (id " + ss + ") but no joint state (id " + js + ")"
                         : "its joint state (id " + js + ") but no sensor frame (id " + ss + ")") +
           "; fix: eb563df sends both on every tick of its state timer: check that it runs that "
           "version (hw/README.md \"Bring-up\")");
    } else if (b.joints != kBoardFrameBytes || !b.joints_fd || b.sensors != kBoardFrameBytes ||
               !b.sensors_fd) {
      note("gripper board: its state frames on ids " + js + " and " + ss +
           " are not the FD 48-byte frames eb563df sends; fix: flash "
           "that version, or check that the board's interface is up with fd on (hw/README.md)");
    }
  }

  // what is still pending: a board joined to the arm's bus has sent its state there by now
  void check_wiring() {
    CanFrame f;
    await_frame(
        buses_, *buses_.arm, 0.0, [](const CanFrame&) { return false; }, f, config_, wrong_);
    if (wrong_.board_on_arm + wrong_.drives_on_board == 0) return;
    char line[400];
    std::snprintf(line, sizeof(line),
                  "wrong bus: %d gripper board frames on the arm bus %s, %d drive replies on the "
                  "board bus %s\n",
                  wrong_.board_on_arm, buses_.arm->name().c_str(), wrong_.drives_on_board,
                  buses_.board->name().c_str());
    r_.report += line;
    // it explains every silence above, so it is the line to act on
    const bool board_on_arm = wrong_.board_on_arm > 0;
    r_.mismatch =
        std::string(board_on_arm ? "gripper board heard on the arm bus "
                                 : "drive replies heard on the board bus ") +
        (board_on_arm ? buses_.arm->name() : buses_.board->name()) +
        ": the buses are joined or swapped; fix: wire the drives and the board to separate "
        "interfaces and give the board's to --board-iface/--board-transport (hw/README.md "
        "\"Buses and ids\")";
  }

  const BusPair& buses_;
  const CanConfig& config_;
  const Progress& progress_;
  const BoardIds& ids_;
  const GripperRanges& g_;
  HwCheckResult r_;
  Misrouted wrong_;
  double board_since_ = 0.0;
};

}  // namespace

HwCheckResult hw_check(Transport& transport, const CanConfig& config, const Progress& progress) {
  return hw_check(BusPair{&transport, &transport}, config, progress);
}

HwCheckResult hw_check(const BusPair& buses, const CanConfig& config, const Progress& progress) {
  check_can_config(config);
  return HwCheck(buses, config, progress).run();
}

}  // namespace rg::hw
