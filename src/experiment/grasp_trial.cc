#include "experiment/grasp_trial.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "control/arm_ik.h"
#include "control/finger_ik.h"
#include "core/error.h"
#include "experiment/command_check.h"
#include "experiment/controller_factory.h"

namespace rg {
namespace {

constexpr double kLiftedHeight = 0.03;       // [m] above its start: the object was carried
constexpr double kFallenTilt = 60.0 * kDeg;  // the object lies on its side
constexpr double kSettleTime = 0.5;          // [s] simulated after the controller finishes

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
  const ArmIkResult home = solve_arm_ik_horizontal(
      PlatformGeometry{}.arm, Eigen::Vector3d(s.arm.home_palm.data()), s.arm.home_yaw);
  if (!home.success) {
    throw ConfigError(std::string("arm.home_palm: no IK solution (") + to_string(home.status) +
                      "); choose a palm position inside the workspace");
  }
  for (int i = 0; i < kArmJoints; ++i) home_q_[i] = home.q[i];
}

TrialResult GraspTrialRunner::run(ControllerKind kind, const std::array<double, 2>& offset,
                                  std::uint64_t seed, const TrialObserver& observer,
                                  const std::function<void(SimBackend&)>& on_backend) const {
  const Scenario& s = scenario_;
  const PlatformGeometry geometry;
  const GraspControllerConfig config = make_controller_config(s, kind);
  GraspController controller(geometry, config);

  SimBackend backend(model_, s, seed);
  // seeded placement variation (scenario `variation.*`): its own stream of the trial seed, so it
  // neither shifts the sensor noise nor changes a trial without variation
  double jitter_x = 0.0, jitter_y = 0.0, jitter_yaw = 0.0;
  if (s.variation.placement > 0 || s.variation.yaw_deg > 0) {
    std::mt19937_64 rng(splitmix64(seed ^ 0x7661726961746eull));
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    jitter_x = s.variation.placement * unit(rng);
    jitter_y = s.variation.placement * unit(rng);
    jitter_yaw = s.variation.yaw_deg * kDeg * unit(rng);
  }
  backend.place_object("object", goal_.target[0] + offset[0] + jitter_x,
                       goal_.target[1] + offset[1] + jitter_y, s.object.yaw + jitter_yaw,
                       s.scene.surface_z);
  // start in the home pose with the hand already open in the controller's nominal pose
  std::array<double, kFingerJoints> finger_q{};
  for (Finger f : {kLeft, kRight}) {
    const TipTarget& t = config.nominal_tip;
    const FingerVector q =
        solve_finger_ik_within_limits(geometry.finger, f, t.x, finger_side(f) * t.y, t.heading).q;
    for (int j = 0; j < kFingerJointsPerFinger; ++j)
      finger_q[f * kFingerJointsPerFinger + j] = q[j];
  }
  backend.reset(home_q_, finger_q);
  backend.configure();
  backend.activate();
  if (on_backend) on_backend(backend);
  const int object_body = mj_name2id(model_, mjOBJ_BODY, "object");
  const Pose3 start = backend.body_pose(object_body);

  TrialResult result;
  TrialRecord& rec = result.record;
  rec.controller = to_string(kind);
  rec.dx_mm = offset[0] * 1e3;
  rec.dy_mm = offset[1] * 1e3;
  rec.obj_start_x_mm = start.pos[0] * 1e3;
  rec.obj_start_y_mm = start.pos[1] * 1e3;
  bool lifted = false, fell_before_lift = false;
  bool lift_seen = false, release_seen = false;
  Pose3 at_release;
  double finished_at = -1.0;
  RobotState state;
  SensorFrame sensors;
  CommandCheck command_check(command_limits(model_, backend.map()));
  Status status = backend.read(state, sensors);
  while (status == Status::kOk && state.time < s.task.time_limit) {
    const JointCommand cmd = controller.update(state, sensors, goal_);
    command_check.check(cmd, state.time);
    // the physics still holds the state the controller just decided on: look before it acts
    const GraspPhase phase = controller.status().phase;
    if (!lift_seen && phase == GraspPhase::kLift) {
      lift_seen = true;
      const std::array<double, 3> in_hand = in_palm_frame(backend, object_body);
      rec.grasp_dx_mm = in_hand[0] * 1e3;
      rec.grasp_dy_mm = in_hand[1] * 1e3;
      rec.grasp_dz_mm = in_hand[2] * 1e3;
    }
    if (!release_seen && phase == GraspPhase::kRelease) {
      release_seen = true;
      // "still in the hand" is the contact test (any finger geom touching the object), not the
      // in-hand offset at lift: contacts are exact in the simulation and need no tolerance
      rec.release_contacts = backend.finger_object_contacts();
      at_release = backend.body_pose(object_body);
    }
    if (observer) observer({state, sensors, controller.status(), backend});
    status = backend.write(cmd);
    if (status != Status::kOk) break;
    status = backend.read(state, sensors);
    const Pose3 object = backend.body_pose(object_body);
    if (object.pos[2] > start.pos[2] + kLiftedHeight) lifted = true;
    if (!lifted && tilt_of(object) > kFallenTilt) {
      fell_before_lift = true;
      break;  // nothing can bring it back: save the rest of the trial's time
    }
    if (controller.status().finished()) {
      if (finished_at < 0) finished_at = state.time;
      if (state.time - finished_at >= kSettleTime) break;
    }
  }
  result.status = controller.status();
  result.simulated = state.time;
  rec.trial_time = state.time;
  rec.time_to_grasp = result.status.grasp_time;
  rec.trigger = to_string(result.status.trigger);
  rec.regrasps = result.status.regrasps;
  for (int i = 0; i < std::min<int>(result.status.regrasps, result.status.regrasp_kinds.size());
       ++i) {
    if (i) rec.regrasp_kinds += "+";
    rec.regrasp_kinds += to_string(result.status.regrasp_kinds[i]);
  }
  for (int i = 0; i < std::min<int>(result.status.regrasps, result.status.regrasp_reasons.size());
       ++i) {
    if (i) rec.regrasp_reasons += "+";
    rec.regrasp_reasons += to_string(result.status.regrasp_reasons[i]);
  }
  rec.ik_unreachable = result.status.ik_unreachable;
  rec.aim_assumed = result.status.aim_assumed;
  rec.arm_ik_held = result.status.arm_ik_held;
  rec.arm_swivel_jumps = result.status.arm_swivel_jumps;
  rec.arm_plans_unreachable = result.status.plans_unreachable;
  rec.first_contact_time = backend.first_finger_contact_time();
  rec.peak_force = backend.peak_tip_force();
  rec.peak_grip_force = backend.peak_grip_force();
  rec.command_violations = command_check.violations();
  for (int k = 0; k < hw::kClampKinds; ++k) {
    rec.wire_clamps[k] = static_cast<int>(backend.wire_clamps().n[k]);
  }
  result.first_command_violation = command_check.first();

  const Pose3 end = backend.body_pose(object_body);
  rec.obj_end_x_mm = end.pos[0] * 1e3;
  rec.obj_end_y_mm = end.pos[1] * 1e3;
  rec.obj_end_z_mm = end.pos[2] * 1e3;
  rec.obj_end_tilt_deg = tilt_of(end) / kDeg;
  rec.obj_end_yaw_deg = yaw_of(end) / kDeg;
  rec.place_error_mm = std::hypot(end.pos[0] - goal_.place[0], end.pos[1] - goal_.place[1]) * 1e3;
  if (release_seen) {
    rec.set_down_mm =
        std::hypot(end.pos[0] - at_release.pos[0], end.pos[1] - at_release.pos[1]) * 1e3;
  }
  // The paper's success: grasped, then transported to the place position. Here: carried (lifted),
  // still in the hand when the release began, and set down there: resting, standing, and no
  // further than set_down_tolerance from where the release began (not dropped from height, not
  // knocked away by the retracting hand). Where the place position ends up relative to
  // task.place_xy depends on how well the controller knows the object in its hand, so
  // place_error_mm is recorded, not gated.
  const bool resting = std::abs(end.pos[2] - start.pos[2]) < 0.01;
  const bool upright = tilt_of(end) < s.task.upright_tolerance_deg * kDeg;
  const bool in_hand_at_release = rec.release_contacts > 0;
  const bool set_down = release_seen && rec.set_down_mm <= s.task.set_down_tolerance * 1e3;
  if (!backend.fault().empty()) {
    rec.outcome = TrialOutcome::kSimFault;
    rec.fault = backend.fault();
  } else if (fell_before_lift) {
    rec.outcome = TrialOutcome::kKnockedOver;
  } else if (result.status.phase == GraspPhase::kDone && lifted && in_hand_at_release && resting &&
             upright && set_down) {
    rec.outcome = TrialOutcome::kSuccess;
  } else if (lifted || result.status.grasp_time >= 0) {
    // carried, or held and lifting when it slipped out; lost before the release, or not set down
    rec.outcome = TrialOutcome::kDropped;
  } else if (!result.status.finished()) {
    rec.outcome = TrialOutcome::kTimeout;
  } else {
    rec.outcome = upright ? TrialOutcome::kMissed : TrialOutcome::kKnockedOver;
  }
  rec.success = rec.outcome == TrialOutcome::kSuccess;
  return result;
}

}  // namespace rg
