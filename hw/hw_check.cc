#include "hw/hw_check.h"

#include <cstdio>

#include "hw/socket_io.h"

namespace rg::hw {
namespace {

// Drains until `pred(frame)` holds for a received frame or `timeout` passes; its length, or -1.
template <class Pred>
int await_frame(Transport& t, double timeout, Pred pred, CanFrame& out) {
  const double deadline = monotonic_now() + timeout;
  RxFrame rx;
  for (;;) {
    while (t.receive(rx) == RxResult::kFrame) {
      if (pred(rx.frame)) {
        out = rx.frame;
        return rx.frame.len;
      }
    }
    const double left = deadline - monotonic_now();
    if (left <= 0) return -1;
    t.wait(left);
  }
}

std::string range_text(Range r) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%g..%g", r.min, r.max);
  return buf;
}

}  // namespace

HwCheckResult hw_check(Transport& transport, const CanConfig& config) {
  check_can_config(config);
  HwCheckResult r;
  const BoardIds& ids = config.gripper.ids;
  transport.set_filter({config.master_id, ids.joint_state, ids.sensors});
  auto note = [&](const std::string& m) {
    if (r.mismatch.empty()) r.mismatch = m;
  };
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config.motors[i];
    // exit-motor-mode: a harmless ping, the drive stays off and replies
    transport.send(encode_motor_special(m.id, MotorFrameKind::kExit));
    CanFrame f;
    const int len = await_frame(
        transport, config.answer_timeout,
        [&](const CanFrame& c) {
          return c.id == config.master_id && motor_reply_id(c) == int(m.id);
        },
        f);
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
  const double board_wait = config.answer_timeout + 2.0 / config.gripper.state_hz;
  const int joints = await_frame(
      transport, board_wait, [&](const CanFrame& c) { return c.id == ids.joint_state; }, f);
  const bool joints_fd = joints >= 0 && f.fd();
  const int sensors = await_frame(
      transport, board_wait, [&](const CanFrame& c) { return c.id == ids.sensors; }, f);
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
  return r;
}

}  // namespace rg::hw
