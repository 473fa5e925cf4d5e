#include "trial/grasp_trial.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "control/home_pose.h"
#include "core/control_loop.h"
#include "core/error.h"
#include "trial/command_check.h"
#include "trial/controller_factory.h"
#include "trial/object_upright.h"
#include "trial/trial_classification.h"
#include "trial/trial_stop.h"

namespace rg {
namespace {

constexpr double kLiftedHeight = 0.03;       // [m] above its start: the object was carried
constexpr double kFallenTilt = 60.0 * kDeg;  // the object lies on its side

double tilt_of(const Pose3& p) {
  // angle between the body's z axis and world up: from the quaternion (w, x, y, z)
  const auto& q = p.quat;
  const double up_z = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  return std::acos(std::clamp(up_z, -1.0, 1.0));
}

double yaw_of(const Pose3& p) {
  // heading of the body's x axis about world z
  const auto& q = p.quat;
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

// The object's centre in the gripper frame (site "palm"), ground truth [m].
std::array<double, 3> in_palm_frame(const SimBackend& backend, int object_body) {
  const mjData* d = backend.data();
  const int site = backend.map().palm_site;
  const mjtNum* origin = d->site_xpos + 3 * site;
  const mjtNum* R = d->site_xmat + 9 * site;  // palm frame -> world, row-major
  const mjtNum* p = d->xpos + 3 * object_body;
  std::array<double, 3> local{};
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) local[i] += R[3 * k + i] * (p[k] - origin[k]);
  }
  return local;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t trial_seed(std::uint64_t seed, ControllerKind kind, int cell) {
  return splitmix64(splitmix64(seed) ^ splitmix64((static_cast<std::uint64_t>(kind) << 32) |
                                                  static_cast<std::uint32_t>(cell)));
}

GraspTrialRunner::GraspTrialRunner(const mjModel* model, const Scenario& s)
    : model_(model), scenario_(s) {
  const int body = mj_name2id(model, mjOBJ_BODY, "object");
  RG_CHECK(body >= 0, "the trial's model has no body 'object'");
  const double centre_z = s.scene.surface_z + object_bottom_depth(model, body);
  goal_.target = {s.task.target_xy[0], s.task.target_xy[1], centre_z};
  goal_.place = {s.task.place_xy[0], s.task.place_xy[1], centre_z};
  goal_.approach_yaw = s.task.approach_yaw;
  goal_.id = 1;
  const PlatformGeometry geometry;
  start_q_ =
      to_joint_array(s.task.start_at_pregrasp
                         ? pregrasp_arm_q(geometry.arm, GraspControllerConfig{}.swivel,
                                          pregrasp_palm(s.task, goal_.target, goal_.approach_yaw),
                                          goal_.approach_yaw)
                         : home_arm_q(geometry.arm, s.arm.home_palm, s.arm.home_yaw));
}

namespace {

// The object displaced by `offset` from the nominal location, plus the seeded placement
// variation (scenario `variation.*`): its own stream of the trial seed, so it neither shifts the
// sensor noise nor changes a trial without variation.
void place_trial_object(SimBackend& backend, const Scenario& s, const Goal& goal,
                        const std::array<double, 2>& offset, std::uint64_t seed) {
  double jitter_x = 0.0, jitter_y = 0.0, jitter_yaw = 0.0;
  if (s.variation.placement > 0 || s.variation.yaw_deg > 0) {
    std::mt19937_64 rng(splitmix64(seed ^ 0x7661726961746eull));
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    jitter_x = s.variation.placement * unit(rng);
    jitter_y = s.variation.placement * unit(rng);
    jitter_yaw = s.variation.yaw_deg * kDeg * unit(rng);
  }
  backend.place_object("object", goal.target[0] + offset[0] + jitter_x,
                       goal.target[1] + offset[1] + jitter_y, s.object.yaw + jitter_yaw,
                       s.scene.surface_z);
}

// What the trial watches tick by tick: the in-hand offset at the lift, the release, whether the
// object was carried or fell, and the settle time once the controller has finished.
class TrialWatch {
 public:
  TrialWatch(const SimBackend& backend, const GraspController& controller, int object_body,
             double time_limit, TrialRecord& rec)
      : backend_(backend),
        controller_(controller),
        object_body_(object_body),
        time_limit_(time_limit),
        rec_(rec),
        start_(backend.body_pose(object_body)),
        round_(!has_upright(backend.model(), object_body)) {}

  // Before the command acts: the physics still holds the state the controller decided on.
  void before_write() {
    const GraspPhase phase = controller_.status().phase;
    if (!lift_seen_ && phase == GraspPhase::kLift) {
      lift_seen_ = true;
      const std::array<double, 3> in_hand = in_palm_frame(backend_, object_body_);
      rec_.grasp_dx_mm = in_hand[0] * 1e3;
      rec_.grasp_dy_mm = in_hand[1] * 1e3;
      rec_.grasp_dz_mm = in_hand[2] * 1e3;
    }
    if (!release_seen_ && phase == GraspPhase::kRelease) {
      release_seen_ = true;
      // "still in the hand" is the contact test (any finger geom touching the object), not the
      // in-hand offset at lift: contacts are exact in the simulation and need no tolerance
      rec_.release_contacts = backend_.finger_object_contacts();
      at_release_ = backend_.body_pose(object_body_);
    }
  }

  // After every read: true ends the trial, as soon as its outcome cannot change (trial_stop.h).
  bool done(const RobotState& state) {
    const Pose3 object = backend_.body_pose(object_body_);
    if (object.pos[2] > start_.pos[2] + kLiftedHeight) lifted_ = true;
    TrialProgress p;
    p.time = state.time;
    p.lifted = lifted_;
    p.tilted_over = !round_ && tilt_of(object) > kFallenTilt;
    if (controller_.status().finished() && finished_at_ < 0) finished_at_ = state.time;
    p.finished_at = finished_at_;
    p.robot_touches = backend_.robot_object_contacts() > 0;
    mjtNum v[6];  // [angular; linear] at the object's centre of mass, world frame
    mj_objectVelocity(backend_.model(), backend_.data(), mjOBJ_BODY, object_body_, v, 0);
    const bool at_rest = mju_norm3(v + 3) < kRestSpeed && mju_norm3(v) < kRestSpin;
    if (!at_rest) {
      rest_since_ = -1.0;
    } else if (rest_since_ < 0) {
      rest_since_ = state.time;
    }
    p.rest_since = rest_since_;
    stop_ = decide_trial_stop(p);
    if (stop_ == TrialStop::kFellBeforeLift) fell_before_lift_ = true;
    if (stop_ != TrialStop::kRunning) return true;
    if (state.time >= time_limit_) stop_ = TrialStop::kTimeLimit;
    return stop_ != TrialStop::kRunning;
  }

  const Pose3& start() const { return start_; }
  const Pose3& at_release() const { return at_release_; }
  bool release_seen() const { return release_seen_; }
  bool lifted() const { return lifted_; }
  bool fell_before_lift() const { return fell_before_lift_; }
  bool round() const { return round_; }
  TrialStop stop() const { return stop_; }

 private:
  const SimBackend& backend_;
  const GraspController& controller_;
  int object_body_;
  double time_limit_;
  TrialRecord& rec_;
  Pose3 start_, at_release_;
  bool round_;
  bool lift_seen_ = false, release_seen_ = false;
  bool lifted_ = false, fell_before_lift_ = false;
  double finished_at_ = -1.0, rest_since_ = -1.0;
  TrialStop stop_ = TrialStop::kRunning;
};

template <typename Enum, std::size_t N>
std::string joined(const std::array<Enum, N>& items, int count) {
  std::string out;
  for (int i = 0; i < std::min<int>(count, N); ++i) {
    if (i) out += "+";
    out += to_string(items[i]);
  }
  return out;
}

void record_controller(const GraspStatus& st, TrialRecord& rec) {
  rec.time_to_grasp = st.grasp_time;
  rec.trigger = to_string(st.trigger);
  rec.regrasps = st.regrasps;
  rec.regrasp_kinds = joined(st.regrasp_kinds, st.regrasps);
  rec.regrasp_reasons = joined(st.regrasp_reasons, st.regrasps);
  rec.ik_unreachable = st.ik_unreachable;
  rec.aim_assumed = st.aim_assumed;
  rec.aim_circle_limited = st.aim_circle_limited;
  rec.arm_ik_held = st.arm_ik_held;
  rec.arm_swivel_jumps = st.arm_swivel_jumps;
  rec.arm_plans_unreachable = st.plans_unreachable;
}

void record_backend(const SimBackend& backend, const CommandCheck& check, TrialRecord& rec) {
  rec.first_contact_time = backend.first_finger_contact_time();
  rec.peak_force = backend.peak_tip_force();
  rec.peak_grip_force = backend.peak_grip_force();
  rec.command_violations = check.violations();
  for (int k = 0; k < hw::kClampKinds; ++k) {
    rec.wire_clamps[k] = static_cast<int>(backend.wire_clamps().n[k]);
  }
}

// Where the object ended up, and from that and what was watched, the outcome. Where the place
// position ends up relative to task.place_xy depends on how well the controller knows the object
// in its hand, so place_error_mm is recorded, not gated.
void record_end(const Scenario& s, const Goal& goal, const SimBackend& backend, int object_body,
                const TrialWatch& watch, const GraspStatus& st, TrialRecord& rec) {
  const Pose3 end = backend.body_pose(object_body);
  rec.obj_end_x_mm = end.pos[0] * 1e3;
  rec.obj_end_y_mm = end.pos[1] * 1e3;
  rec.obj_end_z_mm = end.pos[2] * 1e3;
  rec.obj_end_tilt_deg = tilt_of(end) / kDeg;
  rec.obj_end_yaw_deg = yaw_of(end) / kDeg;
  rec.place_error_mm = std::hypot(end.pos[0] - goal.place[0], end.pos[1] - goal.place[1]) * 1e3;
  if (watch.release_seen()) {
    const Pose3& at = watch.at_release();
    rec.set_down_mm = std::hypot(end.pos[0] - at.pos[0], end.pos[1] - at.pos[1]) * 1e3;
  }
  TrialEvidence e;
  e.sim_fault = !backend.fault().empty();
  e.fell_before_lift = watch.fell_before_lift();
  e.lifted = watch.lifted();
  e.done = st.phase == GraspPhase::kDone;
  e.finished = st.finished();
  e.grasped = st.grasp_time >= 0;
  e.in_hand_at_release = rec.release_contacts > 0;
  e.resting = std::abs(end.pos[2] - watch.start().pos[2]) < 0.01;
  e.upright = watch.round() || tilt_of(end) < s.task.upright_tolerance_deg * kDeg;
  e.set_down = watch.release_seen() && rec.set_down_mm <= s.task.set_down_tolerance * 1e3;
  e.released = watch.release_seen();
  rec.outcome = classify_trial(e);
  rec.set_down = set_down_after(e) ? 1 : 0;
  if (e.sim_fault) rec.fault = backend.fault();
  rec.success = rec.outcome == TrialOutcome::kSuccess;
}

}  // namespace

TrialResult GraspTrialRunner::run(ControllerKind kind, const std::array<double, 2>& offset,
                                  std::uint64_t seed, const TrialObserver& observer,
                                  const std::function<void(SimBackend&)>& on_backend) const {
  const Scenario& s = scenario_;
  const PlatformGeometry geometry;
  const GraspControllerConfig config = make_controller_config(s, kind);
  GraspController controller(geometry, config);

  // the start: the object placed, the arm at home with the hand already open in the
  // controller's nominal pose
  SimBackend backend(model_, s, seed);
  place_trial_object(backend, s, goal_, offset, seed);
  backend.reset(start_q_, open_hand_q(geometry.finger, config.nominal_tip));
  backend.configure();
  backend.activate();
  if (on_backend) on_backend(backend);
  const int object_body = mj_name2id(model_, mjOBJ_BODY, "object");

  TrialResult result;
  TrialRecord& rec = result.record;
  TrialWatch watch(backend, controller, object_body, s.task.time_limit, rec);
  rec.controller = to_string(kind);
  rec.dx_mm = offset[0] * 1e3;
  rec.dy_mm = offset[1] * 1e3;
  rec.obj_start_x_mm = watch.start().pos[0] * 1e3;
  rec.obj_start_y_mm = watch.start().pos[1] * 1e3;

  // the loop
  CommandCheck command_check(command_limits(model_, backend.map()));
  LoopHooks hooks;
  hooks.stop = [&](const RobotState& state, const SensorFrame&) { return watch.done(state); };
  hooks.observe = [&](const RobotState& state, const SensorFrame& sensors,
                      const JointCommand& cmd) {
    command_check.check(cmd, state.time);
    watch.before_write();
    if (observer) observer({state, sensors, controller.status(), backend});
  };
  NoPacing simulated_time;
  ControlLoop loop(backend, controller, simulated_time);
  RobotState state;
  SensorFrame sensors;
  loop.run(goal_, state, sensors, hooks);

  // the record
  result.status = controller.status();
  result.simulated = state.time;
  rec.trial_time = state.time;
  rec.stop = to_string(watch.stop());
  record_controller(result.status, rec);
  record_backend(backend, command_check, rec);
  result.first_command_violation = command_check.first();
  record_end(s, goal_, backend, object_body, watch, result.status, rec);
  return result;
}

}  // namespace rg
