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

}  // namespace

HwCheckResult hw_check(Transport& transport, const CanConfig& config, const Progress& progress) {
  return hw_check(BusPair{&transport, &transport}, config, progress);
}

HwCheckResult hw_check(const BusPair& buses, const CanConfig& config, const Progress& progress) {
  check_can_config(config);
  HwCheckResult r;
  const BoardIds& ids = config.gripper.ids;
  const GripperRanges& g = config.gripper.ranges;
  // both buses let the other's ids through, so a device on the wrong bus is heard
  buses.for_each([&](Transport& bus) {
    bus.set_filter({config.master_id, ids.joint_state, ids.sensors});
  });
  auto note = [&](const std::string& m) {
    if (r.mismatch.empty()) r.mismatch = m;
  };
  if (buses.shared()) {
    r.report += "bus ";
    r.report += buses.arm->name() + ": the drives and the gripper board\n";
  } else {
    r.report += "buses: the drives on ";
    r.report += buses.arm->name() + ", the gripper board on " + buses.board->name() + "\n";
  }
  // the board first, as the backend's configure(): eb563df is silent until a mode frame and then
  // sets up its Dynamixels for seconds (hw/README.md "Power-up"); the limp command before it is
  // what its joint PD starts with
  const double board_since = monotonic_now();
  for (const CanFrame& c : encode_gripper_command(ids, GripperCommand{}, JointTarget{}, g)) {
    buses.board->send(c);
  }
  buses.board->send(encode_board_mode(ids, BoardMode::kCurrentControl));
  Misrouted wrong;
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config.motors[i];
    // exit-motor-mode: a harmless ping, a drive in its menu stays there and replies
    buses.arm->send(encode_motor_special(m.id, MotorFrameKind::kExit));
    CanFrame f;
    const int len = await_frame(
        buses, *buses.arm, config.answer_timeout,
        [&](const CanFrame& c) {
          return c.id == config.master_id && motor_reply_id(c) == int(m.id);
        },
        f, config, wrong);
    const int want = reply_length(m.firmware);
    char line[400];
    std::snprintf(line, sizeof(line),
                  "%s: firmware %s (%d-byte replies), p %s rad, v %s rad/s, kp %s, kd %s, "
                  "t %s N m (reply %s; I_MAX %g A, KT %g N m/A, GR %g); seen: %s\n",
                  device_name(config, i).c_str(), to_string(m.firmware), want,
                  range_text(m.ranges.p).c_str(), range_text(m.ranges.v).c_str(),
                  range_text(m.ranges.kp).c_str(), range_text(m.ranges.kd).c_str(),
                  range_text(m.ranges.t).c_str(), range_text(m.ranges.t_reply).c_str(),
                  m.flash.i_max, m.flash.kt, m.flash.gr,
                  len < 0 ? "no reply" : reply_text(f, m).c_str());
    r.report += line;
    if (len < 0) {
      note(device_name(config, i) + " did not answer within " +
           std::to_string(static_cast<int>(config.answer_timeout * 1e3)) +
           " ms; fix: check its power, wiring and CAN id (hw/README.md \"Bring-up\")");
    } else if (len != want) {
      note(device_name(config, i) + " replies with " + std::to_string(len) +
           " bytes but hw.drive_firmware names " + to_string(m.firmware) + " (" +
           std::to_string(want) + " bytes); fix: set j" + std::to_string(i + 1) +
           "'s version to the firmware it runs (6 bytes: 90061ee or 63b3d11, 7: 08bfade)");
    }
  }
  CanFrame f;
  const double startup_wait = board_startup_timeout(config);
  auto is_joints = [&](const CanFrame& c) { return c.id == ids.joint_state; };
  int joints =
      await_frame(buses, *buses.board, board_since + config.answer_timeout - monotonic_now(),
                  is_joints, f, config, wrong);
  if (joints < 0) {
    if (progress) {
      char buf[240];
      std::snprintf(buf, sizeof(buf),
                    "%s: waiting up to %.1f s for the gripper board's start-up (mode frame sent; "
                    "eb563df sets up its Dynamixels for about %.1f s before it streams)",
                    buses.board->name().c_str(), startup_wait, config.gripper.startup);
      progress(buf);
    }
    joints = await_frame(buses, *buses.board, board_since + startup_wait - monotonic_now(),
                         is_joints, f, config, wrong);
  }
  const double joints_after = monotonic_now() - board_since;
  const bool joints_fd = joints >= 0 && f.fd();
  // the sensor frame follows the joint state on the same timer tick
  const int sensors = await_frame(
      buses, *buses.board, config.answer_timeout + 2.0 / config.gripper.state_hz,
      [&](const CanFrame& c) { return c.id == ids.sensors; }, f, config, wrong);
  const bool sensors_fd = sensors >= 0 && f.fd();
  GripperSensors raw;
  DecodeStats unused;
  const bool have_raw = sensors == kBoardFrameBytes && sensors_fd &&
                        decode_gripper_sensors(f, ids, g, raw, unused) == DecodeResult::kOk;
  char line[600];
  std::snprintf(
      line, sizeof(line),
      "gripper board: firmware eb563df, commands on %u/%u, mode on %u, state on %u and "
      "%u (FD, 48 bytes), p %s rad, v %s rad/s, kp %s, kd %s, t %s N m, wrist bus %s; "
      "seen: joints %s, sensors %s%s\n",
      unsigned(ids.left_command), unsigned(ids.right_command), unsigned(ids.mode),
      unsigned(ids.joint_state), unsigned(ids.sensors), range_text(g.p).c_str(),
      range_text(g.v).c_str(), range_text(g.kp).c_str(), range_text(g.kd).c_str(),
      range_text(g.t).c_str(), config.gripper.wrist_bus ? "on" : "off",
      joints < 0 ? "none" : (std::to_string(joints) + (joints_fd ? " FD" : "")).c_str(),
      sensors < 0 ? "none" : (std::to_string(sensors) + (sensors_fd ? " FD" : "")).c_str(),
      joints < 0
          ? ""
          : (" (streaming " + seconds_text(joints_after) + " after the mode frame)").c_str());
  r.report += line;
  if (have_raw) r.report += "gripper board sensors: " + extras_text(raw) + "\n";
  if (joints < 0 && sensors < 0) {
    note("gripper board (CAN id " + std::to_string(ids.joint_state) +
         ") sent no state frame (ids " + std::to_string(ids.joint_state) + ", " +
         std::to_string(ids.sensors) + ") within " + seconds_text(startup_wait) +
         " of its mode frame (id " + std::to_string(ids.mode) +
         "); fix: check its power, wiring and FD bit rates (1 and 5 Mbit/s), and that it runs "
         "eb563df, which streams only after the mode frame and its Dynamixel start-up "
         "(hw.board_startup; hw/README.md \"Bring-up\")");
  } else if (joints < 0 || sensors < 0) {
    note(std::string("gripper board sent ") +
         (joints < 0 ? "sensor frames (id " + std::to_string(ids.sensors) +
                           ") but no joint state (id " + std::to_string(ids.joint_state) + ")"
                     : "its joint state (id " + std::to_string(ids.joint_state) +
                           ") but no sensor frame (id " + std::to_string(ids.sensors) + ")") +
         "; fix: eb563df sends both on every tick of its state timer: check that it runs that "
         "version (hw/README.md \"Bring-up\")");
  } else if (joints != kBoardFrameBytes || !joints_fd || sensors != kBoardFrameBytes ||
             !sensors_fd) {
    note("gripper board: its state frames on ids " + std::to_string(ids.joint_state) + " and " +
         std::to_string(ids.sensors) +
         " are not the FD 48-byte frames eb563df sends; fix: flash "
         "that version, or check that the board's interface is up with fd on (hw/README.md)");
  }
  // what is still pending: a board joined to the arm's bus has sent its state there by now
  await_frame(
      buses, *buses.arm, 0.0, [](const CanFrame&) { return false; }, f, config, wrong);
  if (wrong.board_on_arm + wrong.drives_on_board > 0) {
    std::snprintf(line, sizeof(line),
                  "wrong bus: %d gripper board frames on the arm bus %s, %d drive replies on the "
                  "board bus %s\n",
                  wrong.board_on_arm, buses.arm->name().c_str(), wrong.drives_on_board,
                  buses.board->name().c_str());
    r.report += line;
    // it explains every silence above, so it is the line to act on
    r.mismatch =
        std::string(wrong.board_on_arm > 0 ? "gripper board heard on the arm bus "
                                           : "drive replies heard on the board bus ") +
        (wrong.board_on_arm > 0 ? buses.arm->name() : buses.board->name()) +
        ": the buses are joined or swapped; fix: wire the drives and the board to separate "
        "interfaces and give the board's to --board-iface/--board-transport (hw/README.md "
        "\"Buses and ids\")";
  }
  return r;
}

}  // namespace rg::hw
