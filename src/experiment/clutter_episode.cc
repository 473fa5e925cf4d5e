#include "experiment/clutter_episode.h"

#include <cmath>
#include <map>
#include <random>

#include "control/home_pose.h"
#include "core/control_loop.h"
#include "core/error.h"
#include "experiment/arm_mover.h"
#include "experiment/clutter_planner.h"
#include "experiment/clutter_scene.h"
#include "experiment/controller_factory.h"
#include "experiment/grasp_trial.h"
#include "render/rgbd_camera.h"
#include "vision/simulated_detector.h"

namespace rg {
namespace {

constexpr double kRetryWait = 0.2;  // [s] simulated between images that showed nothing
// a retry on an object that failed before turns the approach by this much, alternating sides: the
// planner changes what it does, as a person would, rather than repeat the same failure
constexpr double kRetryYaw = 0.35;  // [rad], 20 degrees

// What the ray from site `name` (along its z axis) hits first, named for the attempt's record.
std::string ray_hit(const mjModel* m, const mjData* d, const char* name, int robot_root,
                    int target_body, const ClutterScene& scene, double range) {
  const int site = mj_name2id(m, mjOBJ_SITE, name);
  if (site < 0) return "none";
  const mjtNum* pos = d->site_xpos + 3 * site;
  const mjtNum* mat = d->site_xmat + 9 * site;
  const mjtNum dir[3] = {mat[2], mat[5], mat[8]};
  int geom = -1;
  const mjtNum x = mj_ray(m, d, pos, dir, nullptr, 1, m->site_bodyid[site], &geom);
  if (geom < 0 || x < 0 || x > range) return "none";
  const int body = m->geom_bodyid[geom];
  if (body == target_body) return "target";
  if (m->body_rootid[body] == robot_root) return "robot";
  if (scene.index_of_body(body) >= 0) return "neighbour";
  return "shelf";
}

// pixels of the robot inside any detection box: a picture must be taken with the arm out of it
int arm_pixels_in_boxes(const RgbdFrame& frame, const std::vector<Detection>& detections,
                        int robot_root) {
  int n = 0;
  const CameraIntrinsics& k = frame.intrinsics;
  for (const Detection& det : detections) {
    for (int v = std::max(det.box.v0, 0); v <= std::min(det.box.v1, k.height - 1); ++v) {
      for (int u = std::max(det.box.u0, 0); u <= std::min(det.box.u1, k.width - 1); ++u) {
        n += frame.object[frame.index(u, v)] == robot_root;
      }
    }
  }
  return n;
}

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

  ArmMover mover(config, geometry);
  const Eigen::Vector3d home_palm(s.arm.home_palm.data());
  const ArmVector home_q = home_arm_q(geometry.arm, s.arm.home_palm, s.arm.home_yaw);
  backend.reset(to_joint_array(home_q), open_hand_q(geometry.finger, config.nominal_tip));
  backend.configure();
  backend.activate();
  const int robot_root = model->body_rootid[mj_name2id(model, mjOBJ_BODY, "link1")];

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
  if (!mover.hold(backend, c.settle_time, state, sensors)) {
    fault_end();
    return result;
  }

  RgbdFrame frame;
  std::vector<Detection> detections;
  int empty_images = 0;
  // the planner's memory of its failures: where it aimed, and how often near there
  std::vector<std::pair<Eigen::Vector3d, int>> failed_targets;
  while (static_cast<int>(result.attempts.size()) < attempts) {
    if (scene.count_on_shelf(backend.data()) == 0 &&
        scene.fill(model, backend.mutable_data(), rng) == 0) {
      result.end = "no objects left to put on the shelf";
      break;
    }
    gl.make_current();
    camera.capture(backend.data(), frame);
    detector.detect(frame, detections);
    const int arm_pixels = arm_pixels_in_boxes(frame, detections, robot_root);
    result.arm_pixels_in_boxes += arm_pixels;
    PlannedGrasp plan = plan_clutter_grasp(frame, detections, c, scene.bin(), scene.shelf_z(),
                                           1 + static_cast<int>(result.attempts.size()));
    if (!plan.valid) {
      if (++empty_images >= c.max_empty_captures) {
        result.end = "no detection in " + std::to_string(empty_images) +
                     " images in a row of a shelf with " +
                     std::to_string(scene.count_on_shelf(backend.data())) + " objects";
        break;
      }
      if (!mover.hold(backend, kRetryWait, state, sensors)) {
        fault_end();
        return result;
      }
      continue;
    }
    empty_images = 0;

    ClutterAttempt a;
    a.episode = episode;
    a.attempt = static_cast<int>(result.attempts.size());
    // a target where an attempt failed before: approach it turned, alternating sides
    const Eigen::Vector3d aim(plan.goal.target.data());
    for (const auto& [where, n] : failed_targets) {
      if ((where - aim).head<2>().norm() < c.retry_radius) a.retry = std::max(a.retry, n);
    }
    if (a.retry > 0 && !plan.from_above) {
      plan.goal.approach_yaw += (a.retry % 2 == 1 ? 1.0 : -1.0) * kRetryYaw * ((a.retry + 1) / 2);
    }
    a.approach_yaw = plan.goal.approach_yaw;
    a.arm_pixels_in_boxes = arm_pixels;
    if (hooks.picture) hooks.picture(a.attempt, frame, detections, plan.detection);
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
    bool hits_recorded = false;
    LoopHooks hooks_per_tick;
    hooks_per_tick.stop = [&](const RobotState& now, const SensorFrame&) {
      return controller.status().finished() || now.time - t0 >= s.task.time_limit;
    };
    hooks_per_tick.observe = [&](const RobotState& now, const SensorFrame&, const JointCommand&) {
      const GraspStatus& g = controller.status();
      if (!hits_recorded && g.trigger != TriggerCause::kNone) {
        // the first trigger: what its rays see, from the simulation's ground truth
        hits_recorded = true;
        const mjData* data = backend.data();
        const double range = s.sensors.tof_max_range;
        a.trigger_hits =
            std::string("palm:") +
            ray_hit(model, data, "tof_palm", robot_root, d.truth_body, scene, range) +
            " l_fwd:" + ray_hit(model, data, "tof_l_fwd", robot_root, d.truth_body, scene, range) +
            " r_fwd:" + ray_hit(model, data, "tof_r_fwd", robot_root, d.truth_body, scene, range);
        a.trigger = to_string(g.trigger);
      }
      if (release_at < 0 && g.phase == GraspPhase::kRelease) release_at = now.time;
    };
    NoPacing simulated_time;
    ControlLoop loop(backend, controller, simulated_time);
    Status status =
        loop.run(plan.goal, state, sensors, hooks_per_tick, LoopStart::kStateFresh).status;
    const GraspStatus& g = controller.status();
    // back to the camera-clear pose: the next picture is taken with the arm out of view
    bool home_reachable = true;
    if (status == Status::kOk &&
        !mover.move(backend, home_palm, s.arm.home_yaw, home_q, c.settle_time, state, sensors,
                    a.return_held, home_reachable)) {
      status = Status::kError;
    }
    if (hooks.end) hooks.end(a.attempt, backend);
    a.regrasps = g.regrasps;
    for (int i = 0; i < std::min(g.regrasps, static_cast<int>(g.regrasp_kinds.size())); ++i) {
      if (i > 0) a.regrasp_kinds += '+';
      a.regrasp_kinds += to_string(g.regrasp_kinds[i]);
    }
    if (a.trigger.empty()) a.trigger = to_string(g.trigger);
    a.approach_distance = g.approach_distance;
    a.transit = to_string(g.transit);
    a.arm_plans_unreachable = g.plans_unreachable;
    a.return_joint_space = !home_reachable;
    a.arm_ik_held = g.arm_ik_held;
    a.aim_assumed = g.aim_assumed;
    if (g.grasp_time >= 0) a.pick_time = g.grasp_time - t0;
    if (g.grasp_time >= 0 && release_at >= 0) a.place_time = release_at - g.grasp_time;

    if (target_index >= 0) {
      const ObjectPlace where = scene.where(backend.data(), target_index);
      a.object_end = to_string(where);
      if (where == ObjectPlace::kShelf && !scene.upright(backend.data(), target_index)) {
        a.object_end = "shelf_fallen";
      }
    }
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
    if (!a.success && a.outcome != ClutterOutcome::kSimFault) {
      bool known = false;
      for (auto& [where, n] : failed_targets) {
        if ((where - aim).head<2>().norm() < c.retry_radius) {
          where = aim;
          ++n;
          known = true;
        }
      }
      if (!known) failed_targets.push_back({aim, 1});
    }

    // the person tidies up: what left the shelf goes, as does an object failed too often
    mjData* data = backend.mutable_data();
    if (target_index >= 0 && !a.success && a.outcome != ClutterOutcome::kSimFault &&
        ++scene.object(target_index).failures >= c.max_object_failures) {
      scene.park(data, target_index);
      a.gave_up = true;
    }
    result.attempts.push_back(a);
    if (hooks.done) hooks.done(a);
    if (a.outcome == ClutterOutcome::kSimFault) {
      fault_end();
      return result;
    }
    for (int i = 0; i < static_cast<int>(scene.objects().size()); ++i) {
      const ObjectPlace where = scene.where(data, i);
      if (where == ObjectPlace::kBin || where == ObjectPlace::kElsewhere) scene.park(data, i);
    }
    if (scene.count_on_shelf(data) < c.refill_below && scene.fill(model, data, rng) > 0) {
      if (!mover.hold(backend, c.settle_time, state, sensors)) {
        fault_end();
        return result;
      }
    }
  }
  result.simulated = state.time;
  return result;
}

}  // namespace rg
