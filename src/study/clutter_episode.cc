#include "study/clutter_episode.h"

#include <cmath>
#include <map>
#include <random>

#include "control/home_pose.h"
#include "core/control_loop.h"
#include "core/error.h"
#include "render/rgbd_camera.h"
#include "study/clutter_planner.h"
#include "study/clutter_scene.h"
#include "trial/arm_mover.h"
#include "trial/controller_factory.h"
#include "trial/grasp_trial.h"
#include "vision/simulated_detector.h"

namespace rg {
namespace {

constexpr double kRetryWait = 0.2;  // [s] simulated between images that showed nothing
// a retry on an object that failed before turns the approach by this much, alternating sides: the
// planner changes what it does, as a person would, rather than repeat the same failure
constexpr double kRetryYaw = 0.35;  // [rad], 20 degrees

// The turn of a retry's approach: +1, -1, +2, -2, ... times kRetryYaw for retry 1, 2, 3, 4, ...
double retry_yaw(int retry) {
  return (retry % 2 == 1 ? 1.0 : -1.0) * kRetryYaw * ((retry + 1) / 2);
}

// the planner's memory of its failures: where it aimed, and how often near there
class FailureMemory {
 public:
  explicit FailureMemory(double radius) : radius_(radius) {}
  // the most failures remembered within the radius of `aim`
  int near(const Eigen::Vector3d& aim) const {
    int n = 0;
    for (const auto& [where, k] : failed_) {
      if ((where - aim).head<2>().norm() < radius_) n = std::max(n, k);
    }
    return n;
  }
  // one more failure at `aim`: each place remembered near it moves there and counts it
  void remember(const Eigen::Vector3d& aim) {
    bool known = false;
    for (auto& [where, n] : failed_) {
      if ((where - aim).head<2>().norm() < radius_) {
        where = aim;
        ++n;
        known = true;
      }
    }
    if (!known) failed_.push_back({aim, 1});
  }

 private:
  double radius_;
  std::vector<std::pair<Eigen::Vector3d, int>> failed_;
};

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

CameraConfig camera_config(const ClutterConfig& c, std::uint64_t seed) {
  CameraConfig config;
  config.min_depth = 0.28;  // D435i minimum range
  if (c.depth_noise) config.noise = DepthNoise::d435i();
  config.seed = seed ^ 0xD435ull;
  return config;
}

// the detector knows every object of the pool by its class; anything else is no object
SimulatedDetector make_detector(const ClutterConfig& c, const ClutterScene& scene,
                                std::uint64_t seed) {
  std::map<int, std::string> labels;
  for (const ClutterObject& o : scene.objects()) labels[o.body] = o.kind;
  DetectorNoise noise;
  noise.miss_rate = c.miss_rate;
  noise.false_positives = c.false_positives;
  noise.box_jitter_px = c.box_jitter_px;
  noise.min_pixels = c.min_pixels;
  noise.seed = seed ^ 0xDE7ull;
  return SimulatedDetector(labels, noise);
}

// What the controller's status says of the attempt; t0 [s]: the target received, release_at [s]:
// the release began (-1: never).
void record_controller(const GraspStatus& g, double t0, double release_at, ClutterAttempt& a) {
  a.regrasps = g.regrasps;
  for (int i = 0; i < std::min(g.regrasps, static_cast<int>(g.regrasp_kinds.size())); ++i) {
    if (i > 0) a.regrasp_kinds += '+';
    a.regrasp_kinds += to_string(g.regrasp_kinds[i]);
  }
  if (a.trigger.empty()) a.trigger = to_string(g.trigger);
  a.approach_distance = g.approach_distance;
  a.transit = to_string(g.transit);
  a.arm_plans_unreachable = g.plans_unreachable;
  a.arm_ik_held = g.arm_ik_held;
  a.aim_assumed = g.aim_assumed;
  a.aim_circle_limited = g.aim_circle_limited;
  if (g.grasp_time >= 0) a.pick_time = g.grasp_time - t0;
  if (g.grasp_time >= 0 && release_at >= 0) a.place_time = release_at - g.grasp_time;
}

// An attempt from its plan to its record.
struct AttemptRun {
  ClutterAttempt record;
  Eigen::Vector3d aim = Eigen::Vector3d::Zero();  // the planner's target, as failures are kept
  int truth_body = -1;                            // what the detection is of (ground truth)
  int target_index = -1;                          // its pool index; -1: a detection of nothing
  double t0 = 0.0;                                // [s] the controller received the target
  double release_at = -1;                         // [s] the release began; -1: never
  int free_ticks = 0;  // ticks in a row the lifted target has touched nothing but the robot
};

// One episode, stage by stage (run() lists them). The stages share one simulation, camera and
// detector (what an attempt knocks over stays for the next), so they are members; every random
// stream is seeded from the episode's seed, as the studies' determinism needs.
class EpisodeRunner {
 public:
  EpisodeRunner(const mjModel* model, const Scenario& s, ControllerKind kind, int episode,
                GlBackend gl_backend, const ClutterHooks& hooks)
      : model_(model),
        s_(s),
        c_(s.clutter),
        episode_(episode),
        hooks_(hooks),
        seed_(trial_seed(s.seed, kind, episode)),
        config_(make_controller_config(s, kind)),
        backend_(model, s, seed_),
        scene_(model, c_, s.scene.surface_z),
        rng_(seed_ ^ 0x5CE4E5B9ull),
        mover_(config_, geometry_),
        home_palm_(s.arm.home_palm.data()),
        home_q_(home_arm_q(geometry_.arm, s.arm.home_palm, s.arm.home_yaw)),
        robot_root_(model->body_rootid[mj_name2id(model, mjOBJ_BODY, "link1")]),
        gl_(gl_backend),
        camera_(model, c_.camera, camera_config(c_, seed_)),
        detector_(make_detector(c_, scene_, seed_)),
        failures_(c_.retry_radius) {
    // the shelf stocked, the arm at home with the hand open in the controller's nominal pose
    scene_.park_all(backend_.mutable_data());
    scene_.fill(model_, backend_.mutable_data(), rng_);
    backend_.reset(to_joint_array(home_q_), open_hand_q(geometry_.finger, config_.nominal_tip));
    backend_.configure();
    backend_.activate();
    backend_.read(state_, sensors_);
  }

  ClutterEpisode run(int attempts) {
    if (!hold(c_.settle_time)) return fault_end();
    while (static_cast<int>(result_.attempts.size()) < attempts) {
      if (!stock_shelf()) {
        result_.end = "no objects left to put on the shelf";
        break;
      }
      int arm_pixels = 0;
      PlannedGrasp plan = capture_and_plan(arm_pixels);
      if (!plan.valid) {
        // nothing to grasp in the image: wait and look again, clutter.max_empty_captures times
        if (++empty_images_ >= c_.max_empty_captures) {
          result_.end = nothing_detected();
          break;
        }
        if (!hold(kRetryWait)) return fault_end();
        continue;
      }
      empty_images_ = 0;
      AttemptRun at = prepare_attempt(plan, arm_pixels);
      attempt(plan.goal, at);
      remember_failure(at);
      result_.attempts.push_back(at.record);
      if (hooks_.done) hooks_.done(at.record);
      // MuJoCo warned (or a move stopped): the scene ends there
      if (at.record.outcome == ClutterOutcome::kSimFault) return fault_end();
      if (!tidy_up()) return fault_end();
    }
    result_.simulated = state_.time;
    return result_;
  }

 private:
  // The arm holds the palm where it is for `duration` [s]; false on a fault.
  bool hold(double duration) { return mover_.hold(backend_, duration, state_, sensors_); }

  ClutterEpisode fault_end() {
    result_.end = "simulation fault: " + backend_.fault();
    result_.simulated = state_.time;
    return result_;
  }

  // An empty shelf is filled before the picture; false when nothing is left to put there.
  bool stock_shelf() {
    return scene_.count_on_shelf(backend_.data()) != 0 ||
           scene_.fill(model_, backend_.mutable_data(), rng_) != 0;
  }

  // The picture, its detections and the plan for the closest one (plan.valid false: nothing
  // detected); `arm_pixels`: the robot's pixels inside the detection boxes.
  PlannedGrasp capture_and_plan(int& arm_pixels) {
    gl_.make_current();
    camera_.capture(backend_.data(), frame_);
    detector_.detect(frame_, detections_);
    arm_pixels = arm_pixels_in_boxes(frame_, detections_, robot_root_);
    result_.arm_pixels_in_boxes += arm_pixels;
    return plan_clutter_grasp(frame_, detections_, c_, scene_.bin(), scene_.shelf(),
                              1 + static_cast<int>(result_.attempts.size()));
  }

  std::string nothing_detected() const {
    std::string end = "no detection in ";
    end += std::to_string(empty_images_);
    end += " images in a row of a shelf with ";
    end += std::to_string(scene_.count_on_shelf(backend_.data()));
    end += " objects";
    return end;
  }

  // The attempt's record before it runs, and its plan's retry turn: what the picture showed and
  // what the detection truly is (ground truth the controller never sees).
  AttemptRun prepare_attempt(PlannedGrasp& plan, int arm_pixels) {
    AttemptRun at;
    ClutterAttempt& a = at.record;
    a.episode = episode_;
    a.attempt = static_cast<int>(result_.attempts.size());
    // a target where an attempt failed before: approach it turned, alternating sides
    at.aim = Eigen::Vector3d(plan.goal.target.data());
    a.retry = failures_.near(at.aim);
    if (a.retry > 0 && !plan.from_above) plan.goal.approach_yaw += retry_yaw(a.retry);
    a.approach_yaw = plan.goal.approach_yaw;
    a.arm_pixels_in_boxes = arm_pixels;
    if (hooks_.picture) hooks_.picture(a.attempt, frame_, detections_, plan.detection);
    const Detection& d = detections_[plan.detection];
    a.label = d.label;
    a.detections = static_cast<int>(detections_.size());
    a.strategy = plan.from_above ? "from_above" : "side";
    a.target = plan.goal.target;
    at.truth_body = d.truth_body;
    at.target_index = scene_.index_of_body(d.truth_body);
    if (at.target_index >= 0) {
      const Pose3 p = backend_.body_pose(d.truth_body);
      a.object = scene_.objects()[at.target_index].kind;
      a.truth = p.pos;
      a.target_error = std::hypot(a.target[0] - p.pos[0], a.target[1] - p.pos[1]);
    }
    return at;
  }

  // One attempt: the controller on the loop, the arm back home, the record, the outcome.
  void attempt(const Goal& goal, AttemptRun& at) {
    ClutterAttempt& a = at.record;
    GraspController controller(geometry_, config_);
    if (hooks_.begin) hooks_.begin(a.attempt, backend_, controller.status());
    Status status = grasp(goal, controller, at);
    // back to the camera-clear pose: the next picture is taken with the arm out of view
    bool home_reachable = true;
    if (status == Status::kOk &&
        !mover_.move(backend_, home_palm_, s_.arm.home_yaw, home_q_, c_.settle_time, state_,
                     sensors_, a.return_held, home_reachable)) {
      status = Status::kError;
    }
    if (hooks_.end) hooks_.end(a.attempt, backend_);
    const GraspStatus& g = controller.status();
    record_controller(g, at.t0, at.release_at, a);
    a.return_joint_space = !home_reachable;
    record_object_end(at);
    a.outcome = classify_attempt(evidence(at, g, status));
    if (a.outcome == ClutterOutcome::kSimFault) a.fault = backend_.fault();
    a.success = a.outcome == ClutterOutcome::kSuccess;
  }

  // The controller from receiving the target until it finishes or task.time_limit runs out;
  // the first trigger's ray hits and the start of the release are noted on the way.
  Status grasp(const Goal& goal, GraspController& controller, AttemptRun& at) {
    ClutterAttempt& a = at.record;
    at.t0 = state_.time;
    bool hits_recorded = false;
    LoopHooks hooks;
    hooks.stop = [&](const RobotState& now, const SensorFrame&) {
      return controller.status().finished() || now.time - at.t0 >= s_.task.time_limit;
    };
    hooks.observe = [&](const RobotState& now, const SensorFrame&, const JointCommand&) {
      const GraspStatus& g = controller.status();
      if (!hits_recorded && g.trigger != TriggerCause::kNone) {
        // the first trigger: what its rays see, from the simulation's ground truth
        hits_recorded = true;
        a.trigger_hits = trigger_hits(at.truth_body);
        a.trigger = to_string(g.trigger);
      }
      if (a.carry_struck.empty() &&
          (g.phase == GraspPhase::kLift || g.phase == GraspPhase::kTransport)) {
        // once the lifted target has touched nothing but the robot for kFreeTicks in a row (a
        // lifted object's support contact flickers for a few ticks as it leaves it)
        constexpr int kFreeTicks = 50;
        const std::string touched = carry_struck(at.truth_body);
        if (at.free_ticks >= kFreeTicks) a.carry_struck = touched;
        at.free_ticks = touched.empty() ? at.free_ticks + 1 : 0;
      }
      if (at.release_at < 0 && g.phase == GraspPhase::kRelease) at.release_at = now.time;
    };
    NoPacing simulated_time;
    ControlLoop loop(backend_, controller, simulated_time);
    return loop.run(goal, state_, sensors_, hooks, LoopStart::kStateFresh).status;
  }

  // What the carried target touches other than the robot: "neighbour", a scene geom's name
  // (shelf_side_r, bin_wall_xp, ...), or empty for nothing.
  std::string carry_struck(int target_body) const {
    const mjData* d = backend_.data();
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      const int b1 = model_->geom_bodyid[c.geom1], b2 = model_->geom_bodyid[c.geom2];
      if (b1 != target_body && b2 != target_body) continue;
      const int other = b1 == target_body ? c.geom2 : c.geom1;
      const int body = model_->geom_bodyid[other];
      if (model_->body_rootid[body] == robot_root_) continue;
      if (scene_.index_of_body(body) >= 0) return "neighbour";
      const char* name = mj_id2name(model_, mjOBJ_GEOM, other);
      return name ? name : "geom_" + std::to_string(other);
    }
    return "";
  }

  // e.g. "palm:none l_fwd:neighbour r_fwd:none"
  std::string trigger_hits(int target_body) const {
    const mjData* data = backend_.data();
    const double range = s_.sensors.tof_max_range;
    return std::string("palm:") +
           ray_hit(model_, data, "tof_palm", robot_root_, target_body, scene_, range) +
           " l_fwd:" + ray_hit(model_, data, "tof_l_fwd", robot_root_, target_body, scene_, range) +
           " r_fwd:" + ray_hit(model_, data, "tof_r_fwd", robot_root_, target_body, scene_, range);
  }

  // Where the target is now (ground truth): bin | shelf | shelf_fallen | elsewhere.
  void record_object_end(AttemptRun& at) const {
    if (at.target_index < 0) return;
    const ObjectPlace where = scene_.where(backend_.data(), at.target_index);
    at.record.object_end = to_string(where);
    if (where == ObjectPlace::kShelf && !scene_.upright(backend_.data(), at.target_index)) {
      at.record.object_end = "shelf_fallen";
    }
  }

  ClutterEvidence evidence(const AttemptRun& at, const GraspStatus& g, Status status) const {
    ClutterEvidence e;
    e.sim_fault = !backend_.fault().empty() || status != Status::kOk;
    e.false_positive = at.target_index < 0;
    e.in_bin =
        at.target_index >= 0 && scene_.where(backend_.data(), at.target_index) == ObjectPlace::kBin;
    e.grasped = g.grasp_time >= 0;
    e.finished = g.finished();
    return e;
  }

  // A failure is remembered where it aimed (the next attempt there turns) and counted on its
  // object: the person takes an object away that failed too often.
  void remember_failure(AttemptRun& at) {
    const ClutterAttempt& a = at.record;
    if (a.success || a.outcome == ClutterOutcome::kSimFault) return;
    failures_.remember(at.aim);
    if (at.target_index >= 0 &&
        ++scene_.object(at.target_index).failures >= c_.max_object_failures) {
      scene_.park(backend_.mutable_data(), at.target_index);
      at.record.gave_up = true;
    }
  }

  // the person tidies up: what left the shelf goes (as does an object failed too often,
  // remember_failure), and when few are left the shelf is refilled and settles; false on a fault
  bool tidy_up() {
    mjData* data = backend_.mutable_data();
    for (int i = 0; i < static_cast<int>(scene_.objects().size()); ++i) {
      const ObjectPlace where = scene_.where(data, i);
      if (where == ObjectPlace::kBin || where == ObjectPlace::kElsewhere) scene_.park(data, i);
    }
    if (scene_.count_on_shelf(data) < c_.refill_below && scene_.fill(model_, data, rng_) > 0) {
      return hold(c_.settle_time);
    }
    return true;
  }

  const mjModel* model_;
  const Scenario& s_;
  const ClutterConfig& c_;
  const int episode_;
  const ClutterHooks& hooks_;
  const std::uint64_t seed_;
  const PlatformGeometry geometry_;
  const GraspControllerConfig config_;
  SimBackend backend_;
  ClutterScene scene_;
  std::mt19937_64 rng_;
  ArmMover mover_;
  const Eigen::Vector3d home_palm_;
  const ArmVector home_q_;
  const int robot_root_;
  GlContext gl_;
  RgbdCamera camera_;
  SimulatedDetector detector_;
  RobotState state_;
  SensorFrame sensors_;
  RgbdFrame frame_;
  std::vector<Detection> detections_;
  int empty_images_ = 0;
  FailureMemory failures_;
  ClutterEpisode result_;
};

}  // namespace

ClutterEpisode run_clutter_episode(const mjModel* model, const Scenario& s, ControllerKind kind,
                                   int episode, int attempts, GlBackend gl_backend,
                                   const ClutterHooks& hooks) {
  EpisodeRunner runner(model, s, kind, episode, gl_backend, hooks);
  return runner.run(attempts);
}

}  // namespace rg
