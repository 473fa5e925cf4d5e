#include "sim/sim_backend.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "sim/fingertip_sensor.h"
#include "sim/tof_sensor.h"

namespace rg {
namespace {

const char* warning_name(int i) {
  static const char* names[mjNWARNING] = {
      "mjWARN_INERTIA (singular inertia)",   "mjWARN_CONTACTFULL (contact list full)",
      "mjWARN_CNSTRFULL (constraints full)", "mjWARN_VGEOMFULL (visual geoms full)",
      "mjWARN_BADQPOS (bad qpos)",           "mjWARN_BADQVEL (bad qvel)",
      "mjWARN_BADQACC (bad qacc)",           "mjWARN_BADCTRL (bad ctrl)"};
  return names[i];
}

bool finite(const JointTarget& t) {
  return std::isfinite(t.q_des) && std::isfinite(t.qd_des) && std::isfinite(t.kp) &&
         std::isfinite(t.kd) && std::isfinite(t.tau_ff);
}

double pd(const JointTarget& t, double q, double qd) {
  return t.kp * (t.q_des - q) + t.kd * (t.qd_des - qd) + t.tau_ff;
}

}  // namespace

SimBackend::SimBackend(const mjModel* model, const Scenario& scenario, std::uint64_t seed)
    : m_(model),
      d_(mj_makeData(model)),
      scenario_(scenario),
      map_(map_platform(model, scenario.model.scene)),
      pipeline_(scenario.sensors, seed, scenario.faults),
      seed_(seed) {
  const double dt = m_->opt.timestep;
  controller_ = RateSchedule(scenario.rates.controller_hz, dt);
  arm_pd_ = RateSchedule(scenario.rates.arm_pd_hz, dt);
  finger_pd_ = RateSchedule(scenario.rates.finger_pd_hz, dt);
  sensors_ = RateSchedule(scenario.rates.sensor_hz, dt);
  if (scenario.sim.wire_codecs) wire_.emplace(scenario);
  object_body_ = mj_name2id(m_, mjOBJ_BODY, "object");
  grip_part_.assign(m_->nbody, -1);
  const int finger_base[2] = {mj_name2id(m_, mjOBJ_BODY, "l_base"),
                              mj_name2id(m_, mjOBJ_BODY, "r_base")};
  for (int b = 1; b < m_->nbody; ++b) {
    for (int a = b; a > 0; a = m_->body_parentid[a]) {
      if (a == finger_base[0] || a == finger_base[1]) {
        grip_part_[b] = a == finger_base[0] ? 0 : 1;
        break;
      }
      if (a == map_.gripper_body) grip_part_[b] = 2;
    }
  }
  reset({}, {});
}

void SimBackend::configure() {}  // the model was mapped and checked in the constructor
void SimBackend::activate() { active_ = true; }
void SimBackend::deactivate() {
  active_ = false;
  mju_zero(d_->ctrl, m_->nu);
}

void SimBackend::reset(const std::array<double, kArmJoints>& arm_q,
                       const std::array<double, kFingerJoints>& finger_q) {
  // keep free-joint poses (objects) across the reset of the robot
  std::vector<mjtNum> qpos(d_->qpos, d_->qpos + m_->nq);
  mj_resetData(m_, d_.get());
  mju_copy(d_->qpos, qpos.data(), m_->nq);
  mju_zero(d_->qvel, m_->nv);
  for (int i = 0; i < kArmJoints; ++i) d_->qpos[map_.arm_qpos[i]] = arm_q[i];
  for (int i = 0; i < kFingerJoints; ++i) d_->qpos[map_.finger_qpos[i]] = finger_q[i];
  mj_forward(m_, d_.get());
  for (int i = 0; i < mjNWARNING; ++i) warnings_at_reset_[i] = d_->warning[i].number;
  step_ = 0;
  controller_.reset();
  arm_pd_.reset();
  finger_pd_.reset();
  sensors_.reset();
  observer_schedule_.reset();
  pipeline_.reset(seed_);
  fault_.clear();
  peak_tip_force_ = 0.0;
  peak_grip_force_ = 0.0;
  first_finger_contact_time_ = -1.0;
  wire_clamps_ = {};
  motor_tau_.fill(0.0);
  // hold the initial pose until the first command arrives
  for (int i = 0; i < kArmJoints; ++i) command_.arm[i] = {arm_q[i], 0, 0, 0, 0};
  for (int i = 0; i < kFingerJoints; ++i) command_.finger[i] = {finger_q[i], 0, 0, 0, 0};
  sample_sensors(0.0);
  sensors_.due(0);
  controller_.due(0);  // tick 0 is the controller's first read, at t = 0
}

void SimBackend::place_object(const std::string& name, double x, double y, double yaw,
                              double surface_z) {
  const int body = mj_name2id(m_, mjOBJ_BODY, name.c_str());
  RG_CHECK(body >= 0 && m_->body_jntnum[body] == 1, "object body with a free joint expected");
  const int adr = m_->jnt_qposadr[m_->body_jntadr[body]];
  const double z = surface_z + object_bottom_depth(m_, body) + 1e-4;
  mjtNum* q = d_->qpos + adr;
  q[0] = x;
  q[1] = y;
  q[2] = z;
  q[3] = std::cos(yaw / 2);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(yaw / 2);
  mju_zero(d_->qvel + m_->jnt_dofadr[m_->body_jntadr[body]], 6);
  mj_forward(m_, d_.get());
}

Pose3 SimBackend::body_pose(const std::string& name) const {
  const int body = mj_name2id(m_, mjOBJ_BODY, name.c_str());
  RG_CHECK(body >= 0, "unknown body");
  return body_pose(body);
}

Pose3 SimBackend::body_pose(int body) const {
  Pose3 p;
  for (int i = 0; i < 3; ++i) p.pos[i] = d_->xpos[3 * body + i];
  for (int i = 0; i < 4; ++i) p.quat[i] = d_->xquat[4 * body + i];
  return p;
}

void SimBackend::set_observer(double hz,
                              std::function<void(const mjModel*, const mjData*)> observer) {
  observer_schedule_ = RateSchedule(hz, m_->opt.timestep);
  observer_ = std::move(observer);
}

double SimBackend::now() const { return d_->time; }

Status SimBackend::read(RobotState& state, SensorFrame& sensors) {
  state.time = d_->time;
  for (int i = 0; i < kArmJoints; ++i) {
    state.arm_q[i] = d_->qpos[map_.arm_qpos[i]];
    state.arm_qd[i] = d_->qvel[map_.arm_dof[i]];
    state.arm_tau[i] = d_->ctrl[map_.arm_actuator[i]];
  }
  for (int f = 0; f < 2; ++f) {
    Eigen::Vector4d tau_m;
    for (int j = 0; j < kFingerJointsPerFinger; ++j) tau_m[j] = motor_tau_[f * 4 + j];
    const Eigen::Vector4d tau_joint = map_.coupling[f].transpose() * tau_m;
    for (int j = 0; j < kFingerJointsPerFinger; ++j) {
      const int i = f * kFingerJointsPerFinger + j;
      state.finger_q[i] = d_->qpos[map_.finger_qpos[i]];
      state.finger_qd[i] = d_->qvel[map_.finger_dof[i]];
      state.finger_tau[i] = tau_joint[j];
    }
  }
  sensors = pipeline_.visible(d_->time);
  if (wire_) wire_->state(state, sensors);
  return fault_.empty() ? Status::kOk : Status::kError;
}

Status SimBackend::write(const JointCommand& command) {
  if (!fault_.empty()) return Status::kError;
  // the boundary rejects non-finite commands and clamps the rest to the model's limits
  for (const auto& t : command.arm) {
    if (!finite(t)) {
      fault_ = "non-finite arm command";
      return Status::kError;
    }
  }
  for (const auto& t : command.finger) {
    if (!finite(t)) {
      fault_ = "non-finite finger command";
      return Status::kError;
    }
  }
  command_ = command;
  auto clamp_target = [&](JointTarget& t, int joint) {
    if (m_->jnt_limited[joint]) {
      t.q_des = std::clamp(t.q_des, m_->jnt_range[2 * joint], m_->jnt_range[2 * joint + 1]);
    }
    t.kp = std::max(0.0, t.kp);
    t.kd = std::max(0.0, t.kd);
  };
  for (int i = 0; i < kArmJoints; ++i) {
    clamp_target(command_.arm[i], m_->actuator_trnid[2 * map_.arm_actuator[i]]);
  }
  for (int i = 0; i < kFingerJoints; ++i) clamp_target(command_.finger[i], map_.finger_joint[i]);
  // after the clamp, as CanBackend::write() clamps before it encodes
  if (wire_) command_ = wire_->command(command_, &wire_clamps_);

  // advance to the next controller tick
  const std::int64_t end = controller_.next_step();
  while (step_ < end) {
    const double t0 = d_->time;
    mj_step1(m_, d_.get());
    if (active_) {
      if (arm_pd_.due(step_)) apply_arm_pd();
      if (finger_pd_.due(step_)) apply_finger_pd();
    }
    mj_step2(m_, d_.get());
    track_object_contacts(t0);
    // efc forces and contacts now describe the step's start: sample them with that time
    if (sensors_.due(step_)) sample_sensors(t0);
    if (observer_ && observer_schedule_.due(step_)) observer_(m_, d_.get());
    ++step_;
    if (!check_warnings()) return Status::kError;
  }
  controller_.due(step_);
  return Status::kOk;
}

void SimBackend::apply_arm_pd() {
  for (int i = 0; i < kArmJoints; ++i) {
    const int a = map_.arm_actuator[i];
    const double tau = pd(command_.arm[i], d_->qpos[map_.arm_qpos[i]], d_->qvel[map_.arm_dof[i]]);
    d_->ctrl[a] = std::clamp(tau, m_->actuator_ctrlrange[2 * a], m_->actuator_ctrlrange[2 * a + 1]);
  }
}

void SimBackend::apply_finger_pd() {
  for (int f = 0; f < 2; ++f) {
    Eigen::Vector4d tau_joint;
    for (int j = 0; j < kFingerJointsPerFinger; ++j) {
      const int i = f * kFingerJointsPerFinger + j;
      tau_joint[j] =
          pd(command_.finger[i], d_->qpos[map_.finger_qpos[i]], d_->qvel[map_.finger_dof[i]]);
    }
    // the motors see the joint torques through the cables: tau_motor = R^-T tau_joint
    const Eigen::Vector4d tau_motor = map_.coupling_inv_t[f] * tau_joint;
    for (int j = 0; j < kFingerJointsPerFinger; ++j) {
      const int i = f * kFingerJointsPerFinger + j;
      const int a = map_.finger_actuator[i];
      motor_tau_[i] = std::clamp(tau_motor[j], m_->actuator_ctrlrange[2 * a],
                                 m_->actuator_ctrlrange[2 * a + 1]);
      d_->ctrl[a] = motor_tau_[i];
    }
  }
}

void SimBackend::sample_sensors(double time) {
  measure_tof(m_, d_.get(), map_, scenario_.sensors.tof_max_range, ideal_.proximity);
  ideal_.proximity_valid.fill(true);
  for (int f = 0; f < 2; ++f) {
    const TipMeasurement tip =
        measure_fingertip(m_, d_.get(), map_, f, scenario_.sensors.contact_force_floor);
    ideal_.tip[f] = tip.contact;
    ideal_.tip_valid[f] = true;
    peak_tip_force_ = std::max(peak_tip_force_, tip.force_norm);
  }
  pipeline_.push(time, ideal_);
}

int SimBackend::object_contact_part(const mjContact& c) const {
  const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
  return b1 == object_body_ ? grip_part_[b2] : b2 == object_body_ ? grip_part_[b1] : -1;
}

int SimBackend::finger_object_contacts() const {
  if (object_body_ < 0) return 0;
  int n = 0;
  for (int i = 0; i < d_->ncon; ++i) {
    const int part = object_contact_part(d_->contact[i]);
    if (part == 0 || part == 1) ++n;
  }
  return n;
}

int SimBackend::robot_object_contacts() const {
  if (object_body_ < 0) return 0;
  int n = 0;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    const int other = b1 == object_body_ ? c.geom2 : b2 == object_body_ ? c.geom1 : -1;
    if (other >= 0 && (m_->geom_contype[other] & 2)) ++n;
  }
  return n;
}

void SimBackend::track_object_contacts(double time) {
  if (object_body_ < 0) return;
  // after mj_step2 the contacts and their efc forces belong to the same step
  mjtNum total[3][3] = {};
  bool touching = false;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int part = object_contact_part(c);
    if (part < 0) continue;
    mjtNum local[6], world[3];
    mj_contactForce(m_, d_.get(), i, local);
    mju_mulMatTVec(world, c.frame, local, 3, 3);
    // sum per part in one sign convention: the force on geom2
    const mjtNum sign = m_->geom_bodyid[c.geom2] == object_body_ ? 1.0 : -1.0;
    for (int k = 0; k < 3; ++k) total[part][k] += sign * world[k];
    touching = true;
    if (part != 2 && first_finger_contact_time_ < 0) first_finger_contact_time_ = time;
  }
  if (!touching) return;
  for (const auto& f : total) peak_grip_force_ = std::max(peak_grip_force_, mju_norm3(f));
}

bool SimBackend::check_warnings() {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d_->warning[i].number > warnings_at_reset_[i]) {
      fault_ = std::string(warning_name(i)) + " at t=" + std::to_string(d_->time) + " s";
      return false;
    }
  }
  return true;
}

}  // namespace rg
