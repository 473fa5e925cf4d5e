#include "hw/emulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "control/home_pose.h"
#include "core/error.h"
#include "hw/socket_io.h"

namespace rg::hw {
namespace {

// v_max in motor mode (foc.c: OVERMODULATION 1.0 * v_bus * (DTC_MAX 0.94 - DTC_MIN 0) / sqrt 3) on
// the lab's 24 V supply; the emulator has no motor voltages, so v_ref is 0 and the margin is v_max
constexpr double kBusVoltage = 24.0;
constexpr double kVMax = kBusVoltage * 0.94 / 1.7320508075688772;

}  // namespace

Emulator::Emulator(const Scenario& scenario, const CanConfig& config, Transport& transport,
                   const EmulatorFaults& faults)
    : Emulator(scenario, config, transport, transport, faults) {}

Emulator::Emulator(const Scenario& scenario, const CanConfig& config, Transport& arm_bus,
                   Transport& board_bus, const EmulatorFaults& faults)
    : config_((check_can_config(config), config)),
      buses_{&arm_bus, &board_bus},
      model_(build_model(scenario)),
      faults_(faults),
      fault_rng_(faults.seed) {
  // one write() of the sim backend = one physics step: the emulator is paced by wall time
  Scenario s = scenario;
  s.rates.controller_hz = 1.0 / model_->opt.timestep;
  sim_ = std::make_unique<SimBackend>(model_.get(), s, s.seed);
  // the simulated trial's start (trial/grasp_trial.cc): the object displaced by
  // object.offset from the nominal location, the arm at home facing the approach, the hand open
  // in the scenario controller's nominal pose (the board starts limp, so it is not held there)
  sim_->place_object("object", s.task.target_xy[0] + s.object.offset[0],
                     s.task.target_xy[1] + s.object.offset[1], s.object.yaw, s.scene.surface_z);
  const PlatformGeometry geometry;
  const TipTarget tip = nominal_tip(geometry.finger, s.pose, controller_kind(s.controller.kind));
  sim_->reset(to_joint_array(home_arm_q(geometry.arm, s.arm.home_palm, s.task.approach_yaw)),
              open_hand_q(geometry.finger, tip));
  sim_->configure();
  sim_->activate();
  sim_->read(state_, sensors_);
  std::vector<std::uint32_t> ids;
  for (const MotorConfig& m : config_.motors) ids.push_back(m.id);
  const BoardIds& board = config_.gripper.ids;
  ids.insert(ids.end(), {board.mode, board.left_command, board.right_command});
  // each bus lets the other's ids through, so a frame on the wrong bus is seen and counted
  arm_bus.set_filter(ids);
  board_bus.set_filter(ids);
  boot_time_ = monotonic_now();
  next_state_ = boot_time_;
}

double Emulator::next_board_event() const {
  switch (board_.boot) {
    case BoardBoot::kStreaming:
      return next_state_;
    case BoardBoot::kStartingUp:
      return startup_done_;
    case BoardBoot::kWaitingForMode:
      break;
  }
  return kServeForever;
}

bool Emulator::any_enabled() const {
  // the board never switches off (eb563df): physics follows the drives, as the arm rests on its
  // stops while they are off
  for (const auto& d : drives_) {
    if (d.enabled) return true;
  }
  return false;
}

void Emulator::handle(const CanFrame& f, const Transport& from) {
  // the board's ids 1..4 are the drives' too (fdcan.h vs CAN_ID): the board speaks only CAN FD,
  // the drives only classic CAN, so the frame format tells them apart (hw/README.md "Buses")
  const BoardIds& b = config_.gripper.ids;
  const bool split = !buses_.shared();
  if (f.fd()) {
    if (f.id == b.mode || f.id == b.left_command || f.id == b.right_command) {
      if (split && &from != buses_.board) {
        ++wrong_bus_;  // the board is not on this bus
        return;
      }
      return handle_board(f);
    }
  } else {
    for (int i = 0; i < kArmJoints; ++i) {
      if (f.id != config_.motors[i].id) continue;
      if (split && &from != buses_.arm) {
        ++wrong_bus_;  // no drive is on this bus
        return;
      }
      return handle_drive(i, f);
    }
  }
  decode_.record(DecodeResult::kWrongId);  // not addressed to the robot (or a reply echo)
}

void Emulator::handle_drive(int i, const CanFrame& f) {
  EmulatedDrive& d = drives_[i];
  const MotorConfig& m = config_.motors[i];
  MotorFrameKind kind;
  MotorCommand c;
  // the firmware ignores what it cannot parse, and does not answer it
  if (decode_motor_frame(f, m.id, m.ranges, kind, c, decode_) != DecodeResult::kOk) return;
  switch (kind) {
    case MotorFrameKind::kEnter:
      if (!d.enabled) ++d.enters;
      d.enabled = true;
      d.command = MotorCommand{};
      break;
    case MotorFrameKind::kExit:
      if (d.enabled) {
        ++d.exits;
        d.damped_before_exit = d.command.kp == 0.0 && d.command.kd > 0.0;
      }
      d.enabled = false;
      break;
    case MotorFrameKind::kZero: {
      // only the menu takes it (fsm.c update_fsm: ZERO_CMD under MENU_MODE); in motor mode it is
      // answered and ignored
      if (d.enabled) break;
      const double n = m.direction * m.transmission;
      zero_offset_[i] = n * (state_.arm_q[i] - m.offset);
      break;
    }
    case MotorFrameKind::kCommand:
      if (d.enabled) {
        d.command = c;
        ++d.commands;
      }
      break;
  }
  reply_drive(i);
  // a command frame restarts the peak at the present i_q, after the reply carried the old one
  // (can_tx_rx: pack_reply, then i_mag_max = i_q); in the menu i_q is 0 (reset_foc)
  if (kind == MotorFrameKind::kCommand) d.peak_torque = d.enabled ? motor_torque(i) : 0.0;
}

double Emulator::motor_torque(int i) const {
  const MotorConfig& m = config_.motors[i];
  return state_.arm_tau[i] / (m.direction * m.transmission);
}

void Emulator::handle_board(const CanFrame& f) {
  // during the Dynamixel start-up its receive interrupt is off (dxl_control.cpp: deactivated
  // after "Mode Selected", reactivated before the timers start): what arrives is lost
  if (board_.boot == BoardBoot::kStartingUp) {
    ++board_.ignored_in_startup;
    return;
  }
  BoardFrameKind kind;
  BoardMode mode;
  GripperCommand c = board_.command;
  JointTarget wrist = board_.wrist;
  if (decode_board_frame(f, config_.gripper.ids, config_.gripper.ranges, kind, mode, c, wrist,
                         decode_) != DecodeResult::kOk) {
    return;
  }
  if (kind == BoardFrameKind::kMode) {
    const bool current = mode == BoardMode::kCurrentControl;
    if (board_.boot == BoardBoot::kWaitingForMode) {
      // the wait loop sees MODE_SELECTED at its next tick (HAL_Delay(100) after the CAN start,
      // then HAL_Delay(500) per turn), then runs the Dynamixel start-up
      const double first = boot_time_ + 0.1, poll = config_.gripper.mode_poll;
      const double turns =
          poll > 0 ? std::max(1.0, std::ceil((monotonic_now() - first) / poll)) : 0;
      startup_done_ = first + turns * poll + config_.gripper.startup;
      board_.boot = BoardBoot::kStartingUp;
    }
    if (current && !board_.enabled) ++board_.enables;
    board_.enabled = current;
    return;
  }
  board_.command = c;
  board_.wrist = wrist;
  if (kind != BoardFrameKind::kRightCommand) return;  // the pair is complete with the right one
  ++board_.commands;
  bool limp = true, damped = true;
  // a zero torque arrives as the code below mid-scale (truncation): within one code of zero
  const double t0 = quantum(config_.gripper.ranges.t, kFieldBits);
  for (const JointTarget& t : c) {
    limp = limp && t.kp == 0.0 && t.kd == 0.0 && std::abs(t.tau_ff) <= t0;
  }
  // the pair before this one (its left half was overwritten by this pair's left frame)
  for (const JointTarget& t : last_pair_) damped = damped && t.kp == 0.0 && t.kd > 0.0;
  last_pair_ = c;
  if (limp && board_.commands > 1) {
    ++board_.disables;
    board_.damped_before_disable = damped;
  }
}

void Emulator::reply_drive(int i) {
  if (muted_[i].load()) return;
  const MotorConfig& m = config_.motors[i];
  EmulatedDrive& d = drives_[i];
  const double n = m.direction * m.transmission;
  d.replied = {state_.arm_q[i], state_.arm_qd[i], state_.arm_tau[i], n * d.peak_torque,
               d.voltage_margin};
  MotorReply r = joint_to_reply(d.replied, m);
  r.p -= zero_offset_[i];
  const bool misnamed = i == faults_.wrong_id_drive && sim_->now() >= faults_.after;
  if (misnamed) {
    r.id = static_cast<std::uint8_t>(faults_.wrong_id);
    ++misnamed_;
  }
  send_reply(encode_motor_reply(config_.master_id, r, m.ranges), i, misnamed);
}

void Emulator::send_board_state() {
  if (muted_[kArmJoints].load()) return;
  GripperJoints& s = board_.replied;
  s.q = state_.finger_q;
  s.qd = state_.finger_qd;
  s.tau = state_.finger_tau;
  const GripperConfig& gc = config_.gripper;
  ++board_.state_frames;
  send_reply(encode_gripper_joints(gc.ids, s, gc.ranges), kArmJoints);
  board_.replied_sensors = gripper_sensors_of(sensors_);
  send_reply(encode_gripper_sensors(gc.ids, board_.replied_sensors, gc.ranges), kArmJoints);
}

void Emulator::send_reply(const CanFrame& frame, int device, bool misnamed) {
  const double t = sim_->now();
  const double wall = monotonic_now();
  // the wall-clock instants a test bounds the watchdog by (the simulated `after` drifts from wall
  // time when the host is loaded)
  auto faulted = [&] {
    if (std::isnan(fault_began_[device])) fault_began_[device] = wall;
  };
  if (device == kArmJoints && t >= faults_.board_silent_after) return faulted();
  const bool active = t >= faults_.after;
  if (active && faults_.drop_replies > 0 && uniform_(fault_rng_) < faults_.drop_replies) {
    ++dropped_;
    return faulted();
  }
  const bool corrupt =
      active && faults_.corrupt_replies > 0 && uniform_(fault_rng_) < faults_.corrupt_replies;
  if (corrupt || misnamed) {
    faulted();
  } else if (std::isnan(fault_began_[device])) {
    last_clean_reply_[device] = wall;
  }
  Transport& bus = buses_.of(device);
  if ((corrupt ? bus.send_corrupted(frame) : bus.send(frame)) == Status::kOk) {
    ++replies_;
    corrupted_ += corrupt;
  } else {
    ++send_errors_;
  }
}

bool Emulator::step() {
  JointCommand cmd;
  for (int i = 0; i < kArmJoints; ++i) {
    if (!drives_[i].enabled) continue;  // an off drive applies no torque
    MotorCommand c = drives_[i].command;
    c.p += zero_offset_[i];
    cmd.arm[i] = motor_to_joint(c, config_.motors[i]);
  }
  // its joint PD runs on TIM2, started with the state timer after the start-up
  if (board_.enabled && board_.boot == BoardBoot::kStreaming) {
    for (int i = 0; i < kFingerJoints; ++i) cmd.finger[i] = board_.command[i];
  }
  if (sim_->write(cmd) != Status::kOk || sim_->read(state_, sensors_) != Status::kOk) {
    fault_ = "simulation fault: " + sim_->fault();
    return false;
  }
  for (int i = 0; i < kArmJoints; ++i) {
    EmulatedDrive& d = drives_[i];
    if (!d.enabled) continue;
    d.peak_torque = std::max(d.peak_torque, motor_torque(i));  // foc.c keeps the signed maximum
    d.voltage_margin = kVMax;
  }
  ++steps_;
  return true;
}

Status Emulator::serve(const std::function<bool()>& should_stop, double duration) {
  const double dt = model_->opt.timestep;
  double wall0 = monotonic_now(), sim0 = sim_->now();
  const double end = wall0 + duration;
  RxFrame rx;
  auto drain = [&] {
    while (buses_.arm->receive(rx) == RxResult::kFrame) handle(rx.frame, *buses_.arm);
    if (buses_.shared()) return;
    while (buses_.board->receive(rx) == RxResult::kFrame) handle(rx.frame, *buses_.board);
  };
  // the board's state timer runs whether or not physics does
  const double state_period = 1.0 / config_.gripper.state_hz;
  auto board_timer = [&](double now) {
    if (board_.boot == BoardBoot::kStartingUp && now >= startup_done_) {
      board_.boot = BoardBoot::kStreaming;
      board_.streaming_since = now;
      next_state_ = now;
    }
    if (board_.boot != BoardBoot::kStreaming || now < next_state_) return;
    send_board_state();
    next_state_ += state_period;
    if (next_state_ < now) next_state_ = now + state_period;  // a stall: no burst of catch-up
  };
  while (fault_.empty() && !should_stop() && monotonic_now() < end) {
    drain();
    const double now = monotonic_now();
    board_timer(now);
    if (!any_enabled()) {
      // paused: keep the time base fresh so that power-on does not replay the pause
      wall0 = now;
      sim0 = sim_->now();
      buses_.wait(std::min(0.005, next_board_event() - now));
      continue;
    }
    const double target = sim0 + (now - wall0);
    int burst = 0;
    while (sim_->now() + 0.5 * dt <= target) {
      if (!step()) break;
      // more than 50 steps behind: the host is too slow, drop the backlog instead of racing
      if (++burst > 50) {
        wall0 = monotonic_now();
        sim0 = sim_->now();
        ++resyncs_;
        break;
      }
    }
    const double next = std::min(wall0 + (sim_->now() + dt - sim0), next_board_event());
    buses_.wait(next - monotonic_now());
  }
  drain();
  return fault_.empty() ? Status::kOk : Status::kError;
}

std::string Emulator::summary() const {
  char buf[400];
  int enabled = 0;
  for (const auto& d : drives_) enabled += d.enabled;
  std::snprintf(buf, sizeof(buf),
                "emulator: %.3f s simulated (%llu steps, %llu resyncs), %llu replies, %llu send "
                "errors; frames %llu accepted, %llu rejected; drives in motor mode %d/7, gripper "
                "%s%s%s",
                sim_->now(), static_cast<unsigned long long>(steps_),
                static_cast<unsigned long long>(resyncs_),
                static_cast<unsigned long long>(replies_),
                static_cast<unsigned long long>(send_errors_),
                static_cast<unsigned long long>(decode_.accepted),
                static_cast<unsigned long long>(decode_.rejected()), enabled,
                board_.boot == BoardBoot::kWaitingForMode ? "silent, no mode frame yet"
                : board_.boot == BoardBoot::kStartingUp   ? "in its start-up"
                : board_.enabled                          ? "on"
                                                          : "off",
                fault_.empty() ? "" : "; ", fault_.c_str());
  std::string out = buf;
  if (wrong_bus_ > 0) {
    out += "; ";
    out += std::to_string(wrong_bus_);
    out += " frames for a device of the other bus, ignored";
  }
  if (dropped_ + corrupted_ + misnamed_ > 0) {
    std::snprintf(buf, sizeof(buf),
                  "; injected: %llu replies dropped, %llu corrupted, %llu with a wrong motor id",
                  static_cast<unsigned long long>(dropped_),
                  static_cast<unsigned long long>(corrupted_),
                  static_cast<unsigned long long>(misnamed_));
    out += buf;
  }
  return out;
}

}  // namespace rg::hw
