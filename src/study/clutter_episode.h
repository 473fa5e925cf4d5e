#pragma once
// One seeded clutter scene cleared attempt by attempt (Sec. V-B): capture an image, detect,
// plan the closest detection's grasp, run the reflex controller from receiving the target until
// it releases the object in the bin (or gives up), judge the attempt from the simulation's
// ground truth, tidy up and refill the shelf. Attempts in a scene share one simulation: what an
// attempt knocks over stays for the next.

#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "control/grasp_controller.h"
#include "render/gl_context.h"
#include "render/rgbd_camera.h"
#include "scenario/scenario.h"
#include "sim/sim_backend.h"
#include "study/clutter_outcome.h"
#include "vision/detection.h"

namespace rg {

struct ClutterAttempt {
  int episode = 0;
  int attempt = 0;                 // within the episode
  std::string object = "none";     // the targeted object's true class; "none" for a false positive
  std::string label;               // the detected class
  std::string strategy = "side";   // side | from_above
  int detections = 0;              // in the image the target came from
  std::array<double, 3> target{};  // [m] the planner's target
  std::array<double, 3> truth{};   // [m] the object's true centre when the image was taken
  double target_error = -1.0;      // [m] horizontal |target - truth|; -1 for a false positive
  ClutterOutcome outcome = ClutterOutcome::kMissed;
  bool success = false;
  double pick_time = -1.0;   // [s] target received -> grasp (lift starts); -1 if never
  double place_time = -1.0;  // [s] grasp -> release; -1 if never
  int regrasps = 0;
  std::string regrasp_kinds;  // e.g. "reopen+pull", one per re-grasp
  std::string trigger;
  // what each ray of the trigger saw when it fired (ground truth): palm, left and right forward,
  // each target | neighbour | shelf | robot | none, e.g. "palm:none l_fwd:neighbour r_fwd:none"
  std::string trigger_hits;
  std::string fault;
  // the plan and the arm
  double approach_yaw = 0.0;       // [rad] about world z
  double approach_distance = 0.0;  // [m] the straight segment after any shortening
  std::string transit = "none";    // how the arm reached the pre-grasp (TransitPath)
  // what the target first touched other than the robot once lifted free, during the lift and the
  // carry (ground truth): "neighbour" or a scene geom's name; empty: nothing
  std::string carry_struck;
  int retry = 0;                  // failed attempts on this object before (a retry turns the yaw)
  int arm_plans_unreachable = 0;  // paths no shortening made reachable (they ran, counted)
  int arm_ik_held = 0;            // controller ticks that held the last arm target
  int aim_assumed = 0;  // aimed closes at an object the inward rays had not seen (GraspStatus)
  int aim_circle_limited = 0;   // aimed closes at a clamped or off-palm-ray circle (GraspStatus)
  int return_held = 0;          // ticks the move back to the camera-clear pose held
  int arm_pixels_in_boxes = 0;  // robot pixels inside the detection boxes of its picture
  bool return_joint_space = false;  // no Cartesian path home was reachable: moved in joint space
  // the target's end: bin | shelf | shelf_fallen | elsewhere (none for a false positive)
  std::string object_end = "none";
  bool gave_up = false;  // the object was taken away after clutter.max_object_failures
};

struct ClutterEpisode {
  std::vector<ClutterAttempt> attempts;
  std::string end;              // why it ended before its attempts ran out (empty: it did not)
  int arm_pixels_in_boxes = 0;  // robot pixels inside detection boxes, over every picture
  double simulated = 0.0;       // [s]
};

// Optional per-attempt observation (videos): called before an attempt's controller runs (with
// its live status) and after it ends.
struct ClutterHooks {
  std::function<void(int attempt, SimBackend&, const GraspStatus&)> begin;
  std::function<void(int attempt, SimBackend&)> end;
  std::function<void(const ClutterAttempt&)> done;  // progress
  // the planner's picture of an attempt, its detections and the chosen one (videos)
  std::function<void(int attempt, const RgbdFrame&, const std::vector<Detection>&, int chosen)>
      picture;
};

// `model`: build_clutter_model(scenario). Makes its own GL context for the camera on the calling
// thread. Throws ConfigError for a bad camera or pool.
ClutterEpisode run_clutter_episode(const mjModel* model, const Scenario& scenario,
                                   ControllerKind kind, int episode, int attempts, GlBackend gl,
                                   const ClutterHooks& hooks = {});

}  // namespace rg
