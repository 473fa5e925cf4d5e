#pragma once
// The typed scenario: every parameter of a run, with its default. The controller's own parameter
// structs (control/) are embedded as they are, so a run and the controller's unit tests share
// one set of defaults; scenario_schema.cc registers each field once under its YAML key (with unit,
// range and doc); scenarios/*.yaml set the values a user runs. Units: SI (m, s, kg, N, rad) unless
// a key's name says otherwise (_hz, _deg).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "control/controller_table.h"
#include "control/grasp_controller_config.h"
#include "wire/hw_config.h"

namespace rg {

struct ModelConfig {
  std::string scene = "models/scenes/table.xml";  // relative to the repo root or absolute
  double timestep = 0.001;                        // [s] physics step (<= 2.5 ms)
  // where `scene` was given ("FILE:LINE" or "--set"; empty: the default), so that the model's
  // own checks, made later, name it; not a key
  std::string scene_origin;
};

// "FILE:LINE: model.scene", "--set model.scene" or "model.scene": the key as a message names it
inline std::string scene_key_label(const ModelConfig& m) {
  if (m.scene_origin.empty()) return "model.scene";
  if (m.scene_origin == "--set") return "--set model.scene";
  return m.scene_origin + ": model.scene";
}

// Simulation-only options.
struct SimConfig {
  // every command and reading of the sim backend goes through src/wire/'s CAN codecs (default
  // CanConfig ranges), so the controller sees the wire's quantization and saturation
  bool wire_codecs = false;
};

struct RatesConfig {
  double arm_pd_hz = 1000.0;     // eq. (1) for the arm, evaluated by the backend
  double finger_pd_hz = 500.0;   // eq. (1) for the fingers
  double sensor_hz = 200.0;      // ToF + fingertip sampling (sample-and-hold)
  double controller_hz = 300.0;  // reflex controller update
};

struct SensorConfig {
  double tof_max_range = 0.2;         // [m] VL6180X-class; a miss reads this
  double tof_noise_std = 0.0;         // [m] Gaussian, seeded
  double tof_latency = 0.0;           // [s] delay from sample to availability
  double force_noise_std = 0.0;       // [N] per component, seeded
  double force_latency = 0.0;         // [s]
  double contact_force_floor = 0.05;  // [N] below this normal force the tip reports no contact
};

// Injected sensor faults (sim/sensor_faults.h), seeded from the trial seed; all off by default.
struct SensorFaultConfig {
  double tof_dropout = 0.0;        // probability per ToF sample and channel of reading max range
  int tof_stuck_channel = -1;      // eq. (2) index 0..6 of a ToF channel that freezes; -1 none
  double tof_stuck_time = 0.0;     // [s] from when the stuck channel repeats its last reading
  double tof_spike_prob = 0.0;     // probability per ToF sample and channel of a spike
  double tof_spike_size = 0.05;    // [m] spike magnitude, random sign, clamped to [0, max range]
  double tof_extra_latency = 0.0;  // [s] added to sensors.tof_latency
  double force_bias = 0.0;         // [N] added to both tips' normal force
  double force_noise_std = 0.0;    // [N] extra Gaussian noise per force component
  std::string dead_tip = "none";   // none | left | right: that tip reads zero force, no contact
};

struct ObjectConfig {
  std::string kind = "cup";  // models/objects/<kind>.xml
  // [m] world x/y displacement of the object centre from the nominal grasp location
  // (task.target_xy); the grid study sets it per cell
  std::array<double, 2> offset = {0.0, 0.0};
  double yaw = 0.0;       // [rad] about world z
  double mass = 0.0;      // [kg]; 0 keeps the model file's mass
  double friction = 0.0;  // sliding friction; 0 keeps the model file's
  double scale = 1.0;     // uniform size scale of the model file's geometry
};

// Seeded variation of each trial, as a real trial varies (the success-probability study, `prob`):
// drawn from the trial seed, so any --jobs gives the same trials; all 0 (the default) leaves a
// trial bit-identical to one without it.
struct VariationConfig {
  double placement = 0.0;  // [m] the object's x and y each uniform in +-placement about its cell
  double yaw_deg = 0.0;    // [deg] its yaw uniform in +-yaw_deg about object.yaw
};

struct SceneConfig {
  double surface_z = 0.70;  // [m] height of the support surface the object rests on
  // sliding friction of the support surfaces against every object (world geoms of priority 2,
  // which MuJoCo lets set the pair's friction); 0 keeps the model file's
  double surface_friction = 0.4;
};

// The arm's PD gains (control/arm_tracker.h) and where a run starts.
struct ArmConfig : ArmGains {
  std::array<double, 3> home_palm = {0.25, 0.0, 0.85};  // [m] palm position at start, world
  double home_yaw = 0.0;  // [rad] palm heading about world z there, the palm horizontal
};

struct ControllerConfig {
  std::string kind = "full";  // baseline | partial | full
};

// The controller's motion (control/grasp_controller_config.h) and the trial around it.
struct TaskConfig : TaskMotion {
  std::array<double, 2> target_xy = {0.55, 0.0};   // [m] nominal grasp location, world
  std::array<double, 2> place_xy = {0.45, -0.25};  // [m] where the object is set down
  double approach_yaw = 0.0;                       // [rad]
  // [m] success: xy moved at most this from release to rest; it tells a cup set down (the opening
  // fingers nudge it 1-4 cm) from one dropped from height or knocked away
  double set_down_tolerance = 0.05;
  double upright_tolerance_deg = 20.0;  // success: left standing within this tilt
  // a trial starts at rest at the pre-grasp, the hand open, as if the arm had come in from behind
  // along the approach line (the grid study, docs/grid-study.md); false: at arm.home_palm
  bool start_at_pregrasp = false;
  double time_limit = 15.0;  // [s] simulated, per trial
};

struct GridConfig {
  double step = 0.0125;  // [m] cell size
  // [m] offsets from the nominal location the grid spans (rounded inward to whole cells)
  std::array<double, 2> x_range = {-0.20, 0.10};
  std::array<double, 2> y_range = {-0.10, 0.10};
  std::vector<std::string> controllers = controller_names();
};

// Clutter clearing with the vision planner (Sec. V-B, Table II).
struct ClutterConfig {
  int count = 6;          // objects put on the shelf at the start and at each refill
  int refill_below = 3;   // the "person" refills the shelf when fewer remain on it
  int pool_per_kind = 3;  // copies of each kind in the model (on the shelf or parked)
  std::vector<std::string> kinds = {"apple", "coffee", "cup", "can", "bowl"};  // Fig. 5b's objects
  std::array<double, 2> region_x = {0.44, 0.62};   // [m] where objects are put, world
  std::array<double, 2> region_y = {-0.16, 0.16};  // [m]
  double touch_probability = 0.7;                  // a new object is put against one already there
  int attempts = 20;                               // per run (--attempts)
  int episode_attempts = 10;     // attempts per seeded scene (the unit --jobs runs in parallel)
  int max_object_failures = 3;   // the person takes away an object failed this often
  int max_empty_captures = 3;    // images in a row with no detection end an episode
  double miss_rate = 0.0;        // detector: a visible object is not reported
  double false_positives = 0.0;  // detector: spurious boxes per image (Poisson mean)
  double box_jitter_px = 2.0;    // detector: std of each box edge [px]
  int min_pixels = 150;          // detector: fewer visible pixels are not detected
  double depth_trim = 0.10;      // fraction of depth values dropped at each end
  bool centre_from_top = true;   // planner: the top surface's centroid, not the paper's mean
  bool depth_noise = true;       // D435i-like depth noise
  std::string camera = "d435i";  // model camera of the planner
  bool top_down = true;          // wide, low objects: approach from above (beyond the paper)
  std::vector<std::string> top_down_classes = {"bowl"};  // the classes it is used for
  double top_down_depth = 0.02;  // [m] from above: the tips close this far below the top
  double settle_time = 0.5;      // [s] simulated after each attempt and refill
  double min_gap = 0.003;        // [m] between objects not put against each other
  double retry_radius = 0.03;    // [m] a target this near a failed one is a retry (yaw turns)
};

// hw: the real robot's devices as flashed (wire/hw_config.h, below this layer: the wire's own
// config, which the scenario embeds as it embeds the controller's)

struct Scenario {
  std::uint64_t seed = 1;
  ModelConfig model;
  SimConfig sim;
  RatesConfig rates;
  SensorConfig sensors;
  SensorFaultConfig faults;
  SceneConfig scene;
  ObjectConfig object;
  VariationConfig variation;
  ArmConfig arm;
  FingerGains finger;
  ControllerConfig controller;
  ReflexParams reflex;
  FieldCompliance compliance;  // keys reflex.field_kp_scale, reflex.tip_damping
  GraspParams grasp;
  RegraspGeometry regrasp;  // keys grasp.regrasp_clearance, grasp.pull_depth, grasp.power_wrap_deg
  NominalPoses pose;        // Fig. 3's two hand poses (control/grasp_controller_config.h)
  TaskConfig task;
  GridConfig grid;
  ClutterConfig clutter;
  HwConfig hw;
};

}  // namespace rg
