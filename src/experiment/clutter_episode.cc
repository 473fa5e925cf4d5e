#include "experiment/clutter_episode.h"

#include <cmath>
#include <map>
#include <random>

#include "control/arm_ik.h"
#include "control/finger_ik.h"
#include "core/error.h"
#include "experiment/clutter_planner.h"
#include "experiment/clutter_scene.h"
#include "experiment/controller_factory.h"
#include "experiment/grasp_trial.h"
#include "vision/camera.h"
#include "vision/simulated_detector.h"

namespace rg {
namespace {

constexpr double kRetryWait = 0.2;  // [s] simulated between images that showed nothing

// Holds the arm where it is and the hand open while the scene settles.
class Holder {
 public:
  Holder(const GraspControllerConfig& config, const PlatformGeometry& geometry)
      : config_(config), tracker_(geometry.arm, config.arm) {
    for (Finger f : {kLeft, kRight}) {
      const TipTarget& t = config.nominal_tip;
      open_[f] =
          solve_finger_ik_within_limits(geometry.finger, f, t.x, finger_side(f) * t.y, t.heading).q;
    }
  }
  // Simulates `duration`; false on a fault.
  bool hold(SimBackend& backend, double duration, RobotState& state, SensorFrame& sensors) {
    const PlatformGeometry geometry;
    const FramePose palm = palm_pose(geometry.arm, to_arm_vector(state.arm_q));
    CartesianSample sample;
    sample.p = palm.p;
    sample.yaw = std::atan2(palm.R(1, 0), palm.R(0, 0));
    tracker_.reset();
    const double end = state.time + duration;
    while (state.time < end - 1e-9) {
      JointCommand cmd;
      tracker_.track(sample, state.arm_q, {}, cmd);
      for (Finger f : {kLeft, kRight}) {
        for (int j = 0; j < kFingerJointsPerFinger; ++j) {
          const double kp = j == kAbd ? config_.finger.kp_abd : config_.finger.kp_flex;
          cmd.finger[f * kFingerJointsPerFinger + j] = {open_[f][j], 0.0, kp, config_.finger.kd,
                                                        0.0};
        }
      }
      if (backend.write(cmd) != Status::kOk) return false;
      if (backend.read(state, sensors) != Status::kOk) return false;
    }
    return true;
  }
  const std::array<FingerVector, 2>& open() const { return open_; }

 private:
  GraspControllerConfig config_;
  ArmTracker tracker_;
  std::array<FingerVector, 2> open_{};
};

}  // namespace

const char* to_string(ClutterOutcome outcome) {
  switch (outcome) {
    case ClutterOutcome::kSuccess:
      return "success";
    case ClutterOutcome::kDropped:
      return "dropped";
    case ClutterOutcome::kMissed:
      return "missed";
    case ClutterOutcome::kFalsePositive:
      return "false_positive";
    case ClutterOutcome::kTimeout:
      return "timeout";
    case ClutterOutcome::kSimFault:
      break;
  }
  return "sim_fault";
}

ClutterEpisode run_clutter_episode(const mjModel* model, const Scenario& s, ControllerKind kind,
                                   int episode, int attempts, GlBackend gl_backend,
                                   const ClutterHooks& hooks) {
  ClutterEpisode result;
  const ClutterConfig& c = s.clutter;
  const std::uint64_t seed = trial_seed(s.seed, kind, episode);
  const PlatformGeometry geometry;
  const GraspControllerConfig config = make_controller_config(s, kind);

  SimBackend backend(model, s, seed);
  ClutterScene scene(model, c, s.scene.surface_z);
  std::mt19937_64 rng(seed ^ 0x5CE4E5B9ull);
  scene.park_all(backend.mutable_data());
  scene.fill(model, backend.mutable_data(), rng);

  Holder holder(config, geometry);
  const ArmIkResult home = solve_arm_ik_horizontal(
      geometry.arm, Eigen::Vector3d(s.arm.home_palm.data()), s.task.approach_yaw);
  if (!home.success) throw ConfigError("arm.home_palm: no IK solution; choose a reachable palm");
  std::array<double, kArmJoints> home_q{};
  for (int i = 0; i < kArmJoints; ++i) home_q[i] = home.q[i];
  std::array<double, kFingerJoints> finger_q{};
  for (Finger f : {kLeft, kRight}) {
    for (int j = 0; j < kFingerJointsPerFinger; ++j) {
      finger_q[f * kFingerJointsPerFinger + j] = holder.open()[f][j];
    }
  }
  backend.reset(home_q, finger_q);
  backend.configure();
  backend.activate();

  GlContext gl(gl_backend);
  CameraConfig camera_config;
  camera_config.min_depth = 0.28;  // D435i minimum range
  if (c.depth_noise) camera_config.noise = DepthNoise::d435i();
  camera_config.seed = seed ^ 0xD435ull;
  RgbdCamera camera(model, c.camera, camera_config);
  std::map<int, std::string> labels;
  for (const ClutterObject& o : scene.objects()) labels[o.body] = o.kind;
  DetectorNoise noise;
  noise.miss_rate = c.miss_rate;
  noise.false_positives = c.false_positives;
  noise.box_jitter_px = c.box_jitter_px;
  noise.min_pixels = c.min_pixels;
  noise.seed = seed ^ 0xDE7ull;
  SimulatedDetector detector(labels, noise);

  RobotState state;
  SensorFrame sensors;
  backend.read(state, sensors);
  auto fault_end = [&] {
    result.end = "simulation fault: " + backend.fault();
    result.simulated = state.time;
  };
  if (!holder.hold(backend, c.settle_time, state, sensors)) {
    fault_end();
    return result;
  }

  RgbdFrame frame;
  std::vector<Detection> detections;
  int empty_images = 0;
  while (static_cast<int>(result.attempts.size()) < attempts) {
    if (scene.count_on_shelf(backend.data()) == 0 &&
        scene.fill(model, backend.mutable_data(), rng) == 0) {
      result.end = "no objects left to put on the shelf";
      break;
    }
    gl.make_current();
    camera.capture(backend.data(), frame);
    detector.detect(frame, detections);
    const PlannedGrasp plan = plan_clutter_grasp(frame, detections, c, scene.bin(), scene.shelf_z(),
                                                 1 + static_cast<int>(result.attempts.size()));
    if (!plan.valid) {
      if (++empty_images >= c.max_empty_captures) {
        result.end = "no detection in " + std::to_string(empty_images) +
                     " images in a row of a shelf with " +
                     std::to_string(scene.count_on_shelf(backend.data())) + " objects";
        break;
      }
      if (!holder.hold(backend, kRetryWait, state, sensors)) {
        fault_end();
        return result;
      }
      continue;
    }
    empty_images = 0;

    ClutterAttempt a;
    a.episode = episode;
    a.attempt = static_cast<int>(result.attempts.size());
    const Detection& d = detections[plan.detection];
    a.label = d.label;
    a.detections = static_cast<int>(detections.size());
    a.strategy = plan.from_above ? "from_above" : "side";
    a.target = plan.goal.target;
    const int target_index = scene.index_of_body(d.truth_body);
    if (target_index >= 0) {
      const Pose3 p = backend.body_pose(d.truth_body);
      a.object = scene.objects()[target_index].kind;
      a.truth = p.pos;
      a.target_error = std::hypot(a.target[0] - p.pos[0], a.target[1] - p.pos[1]);
    }

    GraspController controller(geometry, config);
    if (hooks.begin) hooks.begin(a.attempt, backend, controller.status());
    const double t0 = state.time;
    double release_at = -1.0;
    Status status = Status::kOk;
    while (status == Status::kOk && state.time - t0 < s.task.time_limit) {
      const JointCommand cmd = controller.update(state, sensors, plan.goal);
      if (release_at < 0 && controller.status().phase == GraspPhase::kRelease)
        release_at = state.time;
      status = backend.write(cmd);
      if (status != Status::kOk) break;
      status = backend.read(state, sensors);
      if (controller.status().finished()) break;
    }
    const GraspStatus& g = controller.status();
    if (status == Status::kOk)
      status = holder.hold(backend, c.settle_time, state, sensors) ? Status::kOk : Status::kError;
    if (hooks.end) hooks.end(a.attempt, backend);
    a.regrasps = g.regrasps;
    a.trigger = to_string(g.trigger);
    if (g.grasp_time >= 0) a.pick_time = g.grasp_time - t0;
    if (g.grasp_time >= 0 && release_at >= 0) a.place_time = release_at - g.grasp_time;

    if (!backend.fault().empty() || status != Status::kOk) {
      a.outcome = ClutterOutcome::kSimFault;
      a.fault = backend.fault();
    } else if (target_index < 0) {
      a.outcome = ClutterOutcome::kFalsePositive;
    } else if (scene.where(backend.data(), target_index) == ObjectPlace::kBin) {
      // the bin is the place here: not the grid trial's set-down rule (task.set_down_tolerance)
      a.outcome = ClutterOutcome::kSuccess;
    } else if (g.grasp_time >= 0) {
      a.outcome = ClutterOutcome::kDropped;
    } else if (!g.finished()) {
      a.outcome = ClutterOutcome::kTimeout;
    } else {
      a.outcome = ClutterOutcome::kMissed;
    }
    a.success = a.outcome == ClutterOutcome::kSuccess;
    result.attempts.push_back(a);
    if (hooks.done) hooks.done(a);
    if (a.outcome == ClutterOutcome::kSimFault) {
      fault_end();
      return result;
    }

    // the person tidies up: what left the shelf goes, as does an object failed too often
    mjData* data = backend.mutable_data();
    if (target_index >= 0 && !a.success &&
        ++scene.object(target_index).failures >= c.max_object_failures) {
      scene.park(data, target_index);
    }
    for (int i = 0; i < static_cast<int>(scene.objects().size()); ++i) {
      const ObjectPlace where = scene.where(data, i);
      if (where == ObjectPlace::kBin || where == ObjectPlace::kElsewhere) scene.park(data, i);
    }
    if (scene.count_on_shelf(data) < c.refill_below && scene.fill(model, data, rng) > 0) {
      if (!holder.hold(backend, c.settle_time, state, sensors)) {
        fault_end();
        return result;
      }
    }
  }
  result.simulated = state.time;
  return result;
}

}  // namespace rg
