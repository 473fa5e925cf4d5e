#include "hw/can_backend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "hw/socket_io.h"
#include "hw/stop_signal.h"

namespace rg::hw {
namespace {

std::string ms(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f ms", seconds * 1e3);
  return buf;
}

std::array<std::uint32_t, kArmJoints> motor_ids(const CanConfig& c) {
  std::array<std::uint32_t, kArmJoints> ids{};
  for (int i = 0; i < kArmJoints; ++i) ids[i] = c.motors[i].id;
  return ids;
}

}  // namespace

CanBackend::CanBackend(std::unique_ptr<Transport> transport, const CanConfig& config,
                       const PlatformGeometry& geometry)
    : CanBackend(std::move(transport), nullptr, config, geometry) {}

CanBackend::CanBackend(std::unique_ptr<Transport> arm_bus, std::unique_ptr<Transport> board_bus,
                       const CanConfig& config, const PlatformGeometry& geometry)
    : arm_bus_(std::move(arm_bus)),
      board_bus_(std::move(board_bus)),
      config_(config),
      geometry_(geometry),
      limiter_(geometry, config),
      watchdog_(config.watchdog_timeout),
      stats_(1.0 / config.loop_hz),
      period_(1.0 / config.loop_hz),
      replies_(motor_ids(config)) {
  RG_CHECK(arm_bus_ != nullptr, "CanBackend needs a transport");
  buses_ = {arm_bus_.get(), board_bus_ ? board_bus_.get() : arm_bus_.get()};
  last_reply_.fill(-1.0);
  last_t_.fill(std::numeric_limits<double>::quiet_NaN());
  epoch_ = monotonic_now();
}

CanBackend::~CanBackend() { deactivate(); }

double CanBackend::now() const { return monotonic_now() - epoch_; }

const Transport* CanBackend::drain() {
  RxFrame rx;
  const Transport* failed = nullptr;
  buses_.for_each([&](Transport& bus) {
    RxResult r;
    while ((r = bus.receive(rx)) == RxResult::kFrame) handle(rx, bus);
    if (r == RxResult::kError && failed == nullptr) failed = &bus;
  });
  match_replies();
  return failed;
}

void CanBackend::handle(const RxFrame& rx, const Transport& from) {
  const CanFrame& f = rx.frame;
  const GripperConfig& gc = config_.gripper;
  const bool drive_frame = f.id == config_.master_id;
  const bool board_frame = f.id == gc.ids.joint_state || f.id == gc.ids.sensors;
  if (on_wrong_bus(f, from, drive_frame, board_frame)) return;
  if (drive_frame) {
    handle_drive_reply(rx);
  } else if (f.id == gc.ids.joint_state) {
    GripperJoints s;
    if (decode_gripper_joints(f, gc.ids, gc.ranges, s, decode_) != DecodeResult::kOk) return;
    count_board_torque_wraps(s);
    gripper_ = s;
    last_reply_[kArmJoints] = rx.stamp;
    watchdog_.feed(kArmJoints, rx.stamp);
  } else if (f.id == gc.ids.sensors) {
    GripperSensors s;
    if (decode_gripper_sensors(f, gc.ids, gc.ranges, s, decode_) != DecodeResult::kOk) return;
    gripper_sensors_ = s;
    sensors_stamp_ = rx.stamp;
  } else {
    decode_.record(DecodeResult::kWrongId);
  }
}

// with two buses a device speaks on its own only: anything else is a wiring fault or another
// controller, counted and never used
bool CanBackend::on_wrong_bus(const CanFrame& f, const Transport& from, bool drive_frame,
                              bool board_frame) {
  if (!buses_.shared() &&
      ((drive_frame && &from != buses_.arm) || (board_frame && &from != buses_.board))) {
    ++wrong_bus_;
    char buf[160];
    std::snprintf(buf, sizeof(buf), "%s frame (id %u, %s) on the %s bus %s",
                  drive_frame ? "drive reply" : "gripper board", static_cast<unsigned>(f.id),
                  f.fd() ? "FD" : "CAN 2.0", drive_frame ? "board" : "arm", from.name().c_str());
    last_wrong_bus_ = buf;
    return true;
  }
  return false;
}

void CanBackend::handle_drive_reply(const RxFrame& rx) {
  const CanFrame& f = rx.frame;
  const int id = motor_reply_id(f);
  int motor = -1;
  for (int i = 0; i < kArmJoints; ++i) {
    if (static_cast<int>(config_.motors[i].id) == id) motor = i;
  }
  const MotorConfig& m = config_.motors[motor < 0 ? 0 : motor];
  MotorReply reply;
  if (decode_motor_reply(f, config_.master_id, motor < 0 ? -1 : id, m.ranges, reply, decode_) !=
      DecodeResult::kOk) {
    return;
  }
  check_wraps(motor, reply, m);
  drive_replies_[motor] = reply;
  if (phase_ == Phase::kActive) {
    // matched against the requests once the drain is done (match_replies)
    replies_.receive(motor, reply, rx.stamp, use_reply());
    return;
  }
  arm_[motor] = reply_to_joint(reply, m);
  last_reply_[motor] = rx.stamp;
  watchdog_.feed(motor, rx.stamp);
}

// a wrapped position or reply torque is no measurement: the first one found is the fault
void CanBackend::check_wraps(int motor, const MotorReply& reply, const MotorConfig& m) {
  // the drive does not clamp: past +-P_MAX its position wraps to the other end (13 rad reads
  // as -12.0); consecutive replies differ by far less than half the range unless it wrapped
  const double half = 0.5 * (m.ranges.p.max - m.ranges.p.min);
  const bool p_wrapped = have_p_[motor] && std::abs(reply.p - last_p_[motor]) > half;
  wraps_.position += p_wrapped;
  if (p_wrapped && pending_fault_.empty()) {
    char buf[200];
    std::snprintf(buf, sizeof(buf),
                  "%s: position wrapped (%.3f -> %.3f rad at the shaft): it is past the "
                  "drive's P_MIN..P_MAX of +-%.1f rad",
                  device_name(config_, motor).c_str(), last_p_[motor], reply.p, half);
    pending_fault_ = buf;
  }
  last_p_[motor] = reply.p;
  have_p_[motor] = true;
  // the torque field wraps the same way (no clamp in pack_reply): +22 N m on a +-21.84 drive
  // reads -21.69; a wrapped value is no measurement, so it is a fault like a wrapped position.
  // A jump to a value no torque the drive can apply wraps to is a step (reply_torque_wrapped).
  const double t = reply.torque_field();
  if (have_p_[motor] && std::isfinite(last_t_[motor]) &&
      reply_torque_wrapped(last_t_[motor], t, m)) {
    ++wraps_.drive_torque;
    char buf[220];
    std::snprintf(buf, sizeof(buf),
                  "%s: reply torque wrapped (%.2f -> %.2f N m at the shaft): past the drive's "
                  "%.2f..%.2f N m field",
                  device_name(config_, motor).c_str(), last_t_[motor], t, m.ranges.t_reply.min,
                  m.ranges.t_reply.max);
    if (pending_fault_.empty()) pending_fault_ = buf;
  }
  last_t_[motor] = t;
}

void CanBackend::count_board_torque_wraps(const GripperJoints& s) {
  // pack_reply48_joints does not clamp: a joint torque past +-1.44 N m (T_MAX / T_SCALE) wraps to
  // the other end (1.5 reads -1.381), seen as a jump of more than half the field between two
  // frames. The board measures past its field in a firm grasp (its Dynamixels' current limit is
  // far above it) and its torques step faster than its 5 ms frames, so neither unwrapping nor a
  // stop is safe: each is counted and reported (the report's "wrapped fields").
  const Range& r = config_.gripper.ranges.t;
  const double half = 0.5 * (r.max - r.min);
  if (have_board_) {
    for (int j = 0; j < kFingerJoints; ++j) {
      wraps_.board_torque += std::abs(s.tau[j] - gripper_.tau[j]) > half;
    }
    wraps_.board_torque += std::abs(s.wrist_tau - gripper_.wrist_tau) > half;
  }
  have_board_ = true;
}

void CanBackend::match_replies() { replies_.match(use_reply()); }

bool CanBackend::await_reply(int device, double since, double timeout) {
  const double deadline = since + timeout;
  for (;;) {
    if (const Transport* failed = drain()) {
      throw ConfigError(failed->error() + "; check the bus (hw/README.md)");
    }
    const bool answered =
        last_reply_[device] >= since && (device < kArmJoints || sensors_stamp_ >= since);
    if (answered) return true;
    const double left = deadline - monotonic_now();
    if (left <= 0) return false;
    buses_.of(device).wait(left);
  }
}

void CanBackend::send_config(const CanFrame& f, int device) {
  Transport& bus = buses_.of(device);
  if (bus.send(f) != Status::kOk) {
    throw ConfigError(bus.error() + " (sending to " + device_name(config_, device) +
                      "); check the bus (hw/README.md)");
  }
}

void CanBackend::configure() {
  if (phase_ != Phase::kIdle) return;
  check_can_config(config_);  // a drive without its configuration is never enabled
  const BoardIds& ids = config_.gripper.ids;
  // both buses let the other's ids through, so a frame on the wrong bus is seen and counted
  buses_.for_each([&](Transport& bus) {
    bus.set_filter({config_.master_id, ids.joint_state, ids.sensors});
  });
  have_p_.fill(false);
  last_t_.fill(std::numeric_limits<double>::quiet_NaN());
  have_board_ = false;
  // the board first: eb563df is silent until a mode frame, then sets up its Dynamixels for
  // seconds (hw/README.md "Power-up"), so it starts up while the drives are pinged. The limp
  // command goes before the mode frame: its wait loop takes commands, and its joint PD starts
  // with the last one. A board already streaming goes limp and stays in current control.
  const double board_since = monotonic_now();
  for (const CanFrame& f :
       encode_gripper_command(ids, GripperCommand{}, JointTarget{}, config_.gripper.ranges)) {
    send_config(f, kArmJoints);
  }
  send_config(encode_board_mode(ids, BoardMode::kCurrentControl), kArmJoints);
  const std::string fix =
      "; fix: check its power, wiring and CAN id (hw/README.md \"Bring-up\"), or that "
      "`reflexgrasp emulate` serves this bus";
  for (int i = 0; i < kArmJoints; ++i) {
    const double since = monotonic_now();
    // exit-motor-mode is the ping: a drive in its menu stays there and replies
    send_config(encode_motor_special(config_.motors[i].id, MotorFrameKind::kExit), i);
    if (!await_reply(i, since, config_.answer_timeout)) {
      throw ConfigError(buses_.of(i).name() + ": " + device_name(config_, i) +
                        " did not answer within " + ms(config_.answer_timeout) +
                        (wrong_bus_ > 0 ? wrong_bus_text() : fix));
    }
  }
  if (!await_board(board_since)) {
    const bool joints = last_reply_[kArmJoints] >= board_since,
               sensors = sensors_stamp_ >= board_since;
    char heard[160];
    std::snprintf(
        heard, sizeof(heard), "sent %s joint state (id %u) %s sensor frame (id %u)",
        joints ? "its" : "no", static_cast<unsigned>(ids.joint_state),
        joints == sensors ? (joints ? "and its" : "and no") : (joints ? "but no" : "but its"),
        static_cast<unsigned>(ids.sensors));
    throw ConfigError(buses_.of(kArmJoints).name() + ": " + device_name(config_, kArmJoints) + " " +
                      heard + " within " + ms(board_startup_timeout(config_)) +
                      " of its mode frame (id " + std::to_string(ids.mode) + ")" +
                      (wrong_bus_ > 0
                           ? wrong_bus_text()
                           : "; fix: check its power, wiring and FD bit rates (1 and 5 Mbit/s), "
                             "and that it runs eb563df, which streams only after the mode frame "
                             "and its Dynamixel start-up (hw.board_startup; hw/README.md "
                             "\"Bring-up\")"));
  }
  phase_ = Phase::kConfigured;
}

bool CanBackend::await_board(double since) {
  if (await_reply(kArmJoints, since, config_.answer_timeout)) return true;
  const double timeout = board_startup_timeout(config_);
  if (progress_) {
    char buf[240];
    std::snprintf(buf, sizeof(buf),
                  "%s: waiting up to %.1f s for the gripper board's start-up (mode frame sent; "
                  "eb563df sets up its Dynamixels for about %.1f s before it streams)",
                  buses_.of(kArmJoints).name().c_str(), timeout, config_.gripper.startup);
    progress_(buf);
  }
  const bool heard = await_reply(kArmJoints, since, timeout);
  if (heard && progress_) {
    char buf[120];
    std::snprintf(buf, sizeof(buf), "%s streams, %.2f s after its mode frame",
                  device_name(config_, kArmJoints).c_str(), last_reply_[kArmJoints] - since);
    progress_(buf);
  }
  return heard;
}

std::string CanBackend::wrong_bus_text() const {
  return "; " + std::to_string(wrong_bus_) + " frame(s) of a device of the other bus were heard " +
         "(last: " + last_wrong_bus_ +
         "): the buses are joined or swapped; fix: wire the drives and the board to separate "
         "interfaces and give the board's to --board-iface/--board-transport (hw/README.md "
         "\"Buses and ids\")";
}

void CanBackend::fail_activation(int device, const std::string& why) {
  send_exit();
  phase_ = Phase::kConfigured;
  throw ConfigError(buses_.of(device).name() + ": " + why);
}

void CanBackend::activate() {
  check_commandable(config_);  // before any drive enters motor mode
  if (phase_ == Phase::kIdle) configure();
  if (phase_ == Phase::kActive) return;
  fault_.clear();
  stop_reason_.clear();
  // from here on Ctrl-C only sets the flag: a drive already in motor mode is stopped the safe way
  if (!signal_installed_) StopSignal::install();
  signal_installed_ = true;
  // motor mode one drive at a time, in order, each confirmed before the next
  for (int i = 0; i < kArmJoints; ++i) {
    const double since = monotonic_now();
    send_config(encode_motor_special(config_.motors[i].id, MotorFrameKind::kEnter), i);
    if (!await_reply(i, since, config_.answer_timeout)) {
      fail_activation(i, device_name(config_, i) + " did not confirm motor mode within " +
                             ms(config_.answer_timeout) + "; every drive was sent exit-motor-mode");
    }
    const double q = arm_[i].q, margin = config_.activation_margin;
    if (q < geometry_.arm.q_min[i] - margin || q > geometry_.arm.q_max[i] + margin) {
      char buf[200];
      std::snprintf(buf, sizeof(buf),
                    "%s reports q = %.3f rad, outside the joint's limits [%.3f, %.3f]; check its "
                    "zero offset (hw/README.md) before powering the arm",
                    device_name(config_, i).c_str(), q, geometry_.arm.q_min[i],
                    geometry_.arm.q_max[i]);
      fail_activation(i, buf);
    }
  }
  // the board's joint PD runs in its current-control mode; eb563df confirms no mode, so a fresh
  // state frame afterwards is the check that it is still there
  const double since = monotonic_now();
  send_config(encode_board_mode(config_.gripper.ids, BoardMode::kCurrentControl), kArmJoints);
  if (!await_reply(kArmJoints, since, config_.answer_timeout)) {
    fail_activation(kArmJoints, device_name(config_, kArmJoints) + " sent no state within " +
                                    ms(config_.answer_timeout) + " of the mode frame");
  }
  pending_fault_.clear();
  epoch_ = monotonic_now();
  watchdog_.arm(epoch_);
  replies_.reset();
  corrupt_at_activation_ = buses_.rejected();
  malformed_at_activation_ = decode_.rejected();
  wrong_bus_at_activation_ = wrong_bus_;
  stats_.reset();
  unconfirmed_exits_ = 0;
  phase_ = Phase::kActive;
}

void CanBackend::deactivate() {
  if (phase_ == Phase::kActive) safe_stop("deactivated", false);
  if (signal_installed_) {
    StopSignal::uninstall();
    signal_installed_ = false;
  }
}

Status CanBackend::read(RobotState& state, SensorFrame& sensors) {
  if (phase_ != Phase::kActive) return stopped();
  // the loop paces the ticks (core/loop_pacing.h); the backend measures them
  const double t = monotonic_now();
  stats_.tick(t);
  if (const Transport* failed = drain()) {
    safe_stop(failed->error(), true);
    return Status::kError;
  }
  if (StopSignal::requested()) {
    safe_stop("stop requested (Ctrl-C)", false);
    return Status::kStop;
  }
  const int silent = watchdog_.expired(t);
  if (silent >= 0) {
    safe_stop("watchdog: " + device_name(config_, silent) + " sent no reply for " +
                  ms(watchdog_.silence(silent, t)) + " (timeout " + ms(watchdog_.timeout()) + ")" +
                  fault_context(silent),
              true);
    return Status::kError;
  }
  if (!pending_fault_.empty()) {
    safe_stop(pending_fault_, true);
    return Status::kError;
  }
  state.time = t - epoch_;
  for (int i = 0; i < kArmJoints; ++i) {
    state.arm_q[i] = arm_[i].q;
    state.arm_qd[i] = arm_[i].qd;
    state.arm_tau[i] = arm_[i].tau;
  }
  state.finger_q = gripper_.q;
  state.finger_qd = gripper_.qd;
  state.finger_tau = gripper_.tau;
  apply_gripper_sensors(gripper_sensors_, config_.gripper.ranges, config_.gripper.contact_force,
                        sensors);
  sensors.timestamp = sensors_stamp_ - epoch_;
  return Status::kOk;
}

Status CanBackend::write(const JointCommand& command) {
  if (phase_ != Phase::kActive) return stopped();
  JointCommand c = command;
  const LimitResult limited = limiter_.apply(c);
  if (limited.non_finite >= 0) {
    safe_stop(std::string("non-finite command for ") + command_joint_name(limited.non_finite) +
                  " rejected",
              true);
    return Status::kError;
  }
  clamped_ += static_cast<std::uint64_t>(limited.clamped);
  for (int i = 0; i < kCommandJoints; ++i) clamped_by_joint_[i] += limited.clamped_by_joint[i];
  clamped_by_kind_ += limited.by_kind;
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config_.motors[i];
    bool guarded = false;
    const CanFrame frame =
        encode_motor_command(m.id, joint_to_motor(c.arm[i], m), m.ranges, &guarded);
    special_guarded_ += guarded;
    if (buses_.arm->send(frame) != Status::kOk) {
      safe_stop(buses_.arm->error() + " (sending to " + device_name(config_, i) + ")", true);
      return Status::kError;
    }
  }
  replies_.expect_all(monotonic_now(), watchdog_.timeout());
  GripperCommand g;
  for (int i = 0; i < kFingerJoints; ++i) g[i] = c.finger[i];
  // the wrist roll on the board's bus 4 is not ours to move: held at zero if that bus is in
  // use, limp (all zero) otherwise
  const JointTarget wrist = config_.gripper.wrist_bus ? config_.gripper.wrist_hold : JointTarget{};
  for (const CanFrame& f :
       encode_gripper_command(config_.gripper.ids, g, wrist, config_.gripper.ranges)) {
    if (buses_.board->send(f) != Status::kOk) {
      safe_stop(buses_.board->error() + " (sending to " + device_name(config_, kArmJoints) + ")",
                true);
      return Status::kError;
    }
  }
  return Status::kOk;
}

void CanBackend::send_damping() {
  for (int i = 0; i < kArmJoints; ++i) {
    const MotorConfig& m = config_.motors[i];
    const JointTarget damp{arm_[i].q, 0.0, 0.0, config_.arm_damping_kd, 0.0};
    buses_.arm->send(encode_motor_command(m.id, joint_to_motor(damp, m), m.ranges));
  }
  GripperCommand g;
  for (int i = 0; i < kFingerJoints; ++i)
    g[i] = {gripper_.q[i], 0.0, 0.0, config_.finger_damping_kd, 0.0};
  send_gripper(g, config_.gripper.wrist_bus ? config_.gripper.wrist_hold : JointTarget{});
}

void CanBackend::send_gripper(const GripperCommand& g, const JointTarget& wrist) {
  for (const CanFrame& f :
       encode_gripper_command(config_.gripper.ids, g, wrist, config_.gripper.ranges)) {
    buses_.board->send(f);
  }
}

void CanBackend::send_exit() {
  for (int i = 0; i < kArmJoints; ++i) {
    buses_.arm->send(encode_motor_special(config_.motors[i].id, MotorFrameKind::kExit));
  }
  // eb563df has no disable frame (later versions add FA): an all-zero command leaves it limp
  send_gripper(GripperCommand{}, JointTarget{});
}

void CanBackend::safe_stop(const std::string& reason, bool fault) {
  if (phase_ != Phase::kActive) return;
  phase_ = Phase::kStopped;
  stop_reason_ = reason;
  if (fault) fault_ = reason;
  // damping at the loop rate (best effort: on a dead bus the sends fail and we move on), so the
  // arm settles instead of dropping, then motor mode off
  const double end = monotonic_now() + config_.damping_time;
  do {
    send_damping();
    drain();
    sleep_until(std::min(end, monotonic_now() + period_));
  } while (monotonic_now() < end);
  const double since = monotonic_now();
  send_exit();
  unconfirmed_exits_ = 0;
  for (int i = 0; i < kDevices; ++i) {
    bool ok = false;
    try {
      ok = await_reply(i, since, config_.answer_timeout);
    } catch (const ConfigError&) {
      ok = false;  // the bus is gone; the drives' own timeouts take over
    }
    if (!ok) ++unconfirmed_exits_;
  }
}

std::string CanBackend::fault_context(int silent) const {
  // what the bus did since activation that explains the silence
  std::string out;
  auto add = [&](std::uint64_t n, const std::string& what) {
    if (n == 0) return;
    out += (out.empty() ? "; " : ", ") + std::to_string(n) + " " + what;
  };
  // lost for sure, plus the requests still waiting (a dead drive's never expire before this)
  const std::uint64_t unanswered = replies_.missing()[silent] + replies_.outstanding(silent);
  add(unanswered, "of its replies missing");
  add(replies_.wrong_motor(),
      "replies from the wrong motor (last: " + replies_.last_wrong_motor() + ")");
  add(buses_.rejected() - corrupt_at_activation_, "corrupt frames");
  add(decode_.rejected() - malformed_at_activation_, "malformed frames");
  add(wrong_bus_ - wrong_bus_at_activation_,
      "frames on the wrong bus (last: " + last_wrong_bus_ + ")");
  return out;
}

namespace {
unsigned long long ull(std::uint64_t v) { return static_cast<unsigned long long>(v); }
}  // namespace

std::string CanBackend::report() const {
  std::string out = stats_.summary();
  out += report_frames();
  out += report_clamps();
  out += report_replies();
  if (special_guarded_ > 0) {
    out += "\nspecial-frame guard: " + std::to_string(special_guarded_) +
           " command(s) would have read as enter/exit/zero; sent with kd one code lower";
  }
  if (wraps_.total() > 0) {
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "\nwrapped fields: %llu (position %llu, drive torque %llu, board torque "
                  "%llu)",
                  ull(wraps_.total()), ull(wraps_.position), ull(wraps_.drive_torque),
                  ull(wraps_.board_torque));
    out += buf;
  }
  out += "\nstop: " + (stop_reason_.empty() ? std::string("still active") : stop_reason_);
  if (unconfirmed_exits_ > 0) {
    out += "; " + std::to_string(unconfirmed_exits_) + " device(s) did not confirm exit-motor-mode";
  }
  return out;
}

std::string CanBackend::report_frames() const {
  char buf[512];
  std::string out;
  buses_.for_each([&](const Transport& bus) {
    const TransportStats& t = bus.stats();
    const char* role = buses_.shared() ? "" : &bus == buses_.arm ? "arm " : "board ";
    std::snprintf(buf, sizeof(buf),
                  "\n%sbus %s: sent %llu, received %llu, corrupt %llu, bus errors %llu, send "
                  "errors %llu",
                  role, bus.name().c_str(), ull(t.sent), ull(t.received), ull(t.rejected),
                  ull(t.bus_errors), ull(t.send_errors));
    out += buf;
  });
  std::snprintf(buf, sizeof(buf),
                "\nframes: %llu accepted, %llu rejected (wrong id %llu, wrong length %llu, out "
                "of range %llu)",
                ull(decode_.accepted), ull(decode_.rejected()), ull(decode_.wrong_id),
                ull(decode_.wrong_length), ull(decode_.out_of_range));
  out += buf;
  if (wrong_bus_ > 0) {
    out += "; " + std::to_string(wrong_bus_) +
           " on the wrong bus, dropped (last: " + last_wrong_bus_ + ")";
  }
  return out;
}

std::string CanBackend::report_clamps() const {
  std::string out = "\nclamped command fields: " + std::to_string(clamped_);
  const char* sep = " (";
  for (int i = 0; i < kCommandJoints; ++i) {
    if (clamped_by_joint_[i] == 0) continue;
    out += sep + std::string(command_joint_name(i)) + " " + std::to_string(clamped_by_joint_[i]);
    sep = ", ";
  }
  if (*sep == ',') out += ")";
  if (clamped_by_kind_.total() > 0) out += "; by field: " + clamp_counts_text(clamped_by_kind_);
  return out;
}

std::string CanBackend::report_replies() const {
  const auto& missing_by_device = replies_.missing();
  const std::uint64_t wrong_motor = replies_.wrong_motor();
  std::uint64_t missing = 0;
  for (std::uint64_t n : missing_by_device) missing += n;
  if (missing + wrong_motor == 0) return "";
  std::string out = "\nreplies: " + std::to_string(missing) + " missing";
  const char* sep = " (";
  for (int i = 0; i < kDevices; ++i) {
    if (missing_by_device[i] == 0) continue;
    out += sep + device_name(config_, i) + " " + std::to_string(missing_by_device[i]);
    sep = ", ";
  }
  if (*sep == ',') out += ")";
  out += ", " + std::to_string(wrong_motor) + " from the wrong motor";
  if (wrong_motor > 0) out += " (last: " + replies_.last_wrong_motor() + ")";
  return out;
}

}  // namespace rg::hw
