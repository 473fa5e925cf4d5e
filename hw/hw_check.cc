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

std::string range_text(Range r) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%g..%g", r.min, r.max);
  return buf;
}

}  // namespace

HwCheckResult hw_check(Transport& transport, const CanConfig& config) {
  return hw_check(BusPair{&transport, &transport}, config);
}

HwCheckResult hw_check(const BusPair& buses, const CanConfig& config) {
  check_can_config(config);
  HwCheckResult r;
  const BoardIds& ids = config.gripper.ids;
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
  Misrouted wrong;
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config.motors[i];
    // exit-motor-mode: a harmless ping, the drive stays off and replies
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
                  len < 0 ? "no reply" : (std::to_string(len) + "-byte reply").c_str());
    r.report += line;
    if (len < 0) {
      note(device_name(config, i) + " did not answer within " +
           std::to_string(static_cast<int>(config.answer_timeout * 1e3)) +
           " ms; fix: check its power, wiring and CAN id (hw/README.md)");
    } else if (len != want) {
      note(device_name(config, i) + " replies with " + std::to_string(len) +
           " bytes but hw.drive_firmware names " + to_string(m.firmware) + " (" +
           std::to_string(want) + " bytes); fix: set j" + std::to_string(i + 1) +
           "'s version to the firmware it runs (6 bytes: 90061ee or 63b3d11, 7: 08bfade)");
    }
  }
  const GripperRanges& g = config.gripper.ranges;
  CanFrame f;
  // the board is heard on its timer; a limp command moves nothing (in eb563df the Dynamixels wait
  // for a mode frame) and over UDP tells the emulator where to send
  for (const CanFrame& c : encode_gripper_command(ids, GripperCommand{}, JointTarget{}, g)) {
    buses.board->send(c);
  }
  const double board_wait = config.answer_timeout + 2.0 / config.gripper.state_hz;
  const int joints = await_frame(
      buses, *buses.board, board_wait, [&](const CanFrame& c) { return c.id == ids.joint_state; },
      f, config, wrong);
  const bool joints_fd = joints >= 0 && f.fd();
  const int sensors = await_frame(
      buses, *buses.board, board_wait, [&](const CanFrame& c) { return c.id == ids.sensors; }, f,
      config, wrong);
  const bool sensors_fd = sensors >= 0 && f.fd();
  char line[400];
  std::snprintf(
      line, sizeof(line),
      "gripper board: firmware eb563df, commands on %u/%u, mode on %u, state on %u and "
      "%u (FD, 48 bytes), p %s rad, v %s rad/s, kp %s, kd %s, t %s N m, wrist bus %s; "
      "seen: joints %s, sensors %s\n",
      unsigned(ids.left_command), unsigned(ids.right_command), unsigned(ids.mode),
      unsigned(ids.joint_state), unsigned(ids.sensors), range_text(g.p).c_str(),
      range_text(g.v).c_str(), range_text(g.kp).c_str(), range_text(g.kd).c_str(),
      range_text(g.t).c_str(), config.gripper.wrist_bus ? "on" : "off",
      joints < 0 ? "none" : (std::to_string(joints) + (joints_fd ? " FD" : "")).c_str(),
      sensors < 0 ? "none" : (std::to_string(sensors) + (sensors_fd ? " FD" : "")).c_str());
  r.report += line;
  if (joints != kBoardFrameBytes || !joints_fd || sensors != kBoardFrameBytes || !sensors_fd) {
    note("gripper board: expected its FD 48-byte state frames on ids " +
         std::to_string(ids.joint_state) + " and " + std::to_string(ids.sensors) +
         " (eb563df); fix: flash that version, check the FD bit rates and wiring (hw/README.md)");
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
    note(std::string(wrong.board_on_arm > 0 ? "gripper board heard on the arm bus "
                                            : "drive replies heard on the board bus ") +
         (wrong.board_on_arm > 0 ? buses.arm->name() : buses.board->name()) +
         ": the buses are joined or swapped; fix: wire the drives and the board to separate "
         "interfaces and give the board's to --board-iface/--board-transport (hw/README.md "
         "\"Buses and ids\")");
  }
  return r;
}

}  // namespace rg::hw
