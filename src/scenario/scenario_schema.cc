#include "scenario/scenario_schema.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace rg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
  double lo = -kInf;
  double hi = kInf;
};

std::string range_text(Range r) {
  std::ostringstream s;
  s << "[" << r.lo << ", " << r.hi << "]";
  return s.str();
}

double to_number(const YAML::Node& node, Range r) {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v)) {
    throw ConfigError("expected a number, got '" +
                      (node.IsScalar() ? printable(node.Scalar()) : "a list/map") + "'");
  }
  if (!std::isfinite(v)) throw ConfigError("value must be finite");
  if (v < r.lo || v > r.hi) {
    throw ConfigError("value " + printable(node.Scalar()) + " is out of range " + range_text(r));
  }
  return v;
}

using Keys = std::vector<ScenarioKey>;

// `get` is a lambda Scenario& -> field&; the const overload of emit reuses it.
template <class Get>
void add_number(Keys& keys, const char* name, Get get, Range r, const char* doc) {
  keys.push_back(
      {name, std::string(doc) + " " + range_text(r),
       [get, r](Scenario& s, const YAML::Node& n) { get(s) = to_number(n, r); },
       [get](const Scenario& s, YAML::Emitter& e) { e << get(const_cast<Scenario&>(s)); }, r.lo,
       r.hi});
}

template <class Get>
void add_count(Keys& keys, const char* name, Get get, Range r, const char* doc) {
  keys.push_back(
      {name, std::string(doc) + " " + range_text(r),
       [get, r](Scenario& s, const YAML::Node& n) {
         const double v = to_number(n, r);
         if (v != std::floor(v)) throw ConfigError("expected an integer");
         get(s) = static_cast<std::remove_reference_t<decltype(get(s))>>(v);
       },
       [get](const Scenario& s, YAML::Emitter& e) { e << get(const_cast<Scenario&>(s)); }});
}

template <class Get>
void add_bool(Keys& keys, const char* name, Get get, const char* doc) {
  keys.push_back(
      {name, std::string(doc) + " (true|false)",
       [get](Scenario& s, const YAML::Node& n) {
         bool v = false;
         if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
           throw ConfigError("expected true or false");
         }
         get(s) = v;
       },
       [get](const Scenario& s, YAML::Emitter& e) { e << get(const_cast<Scenario&>(s)); }});
}

template <class Get>
void add_string(Keys& keys, const char* name, Get get, std::vector<std::string> allowed,
                const char* doc) {
  std::string allowed_text;
  for (const auto& a : allowed) allowed_text += (allowed_text.empty() ? "" : "|") + a;
  keys.push_back(
      {name, std::string(doc) + (allowed.empty() ? "" : " (" + allowed_text + ")"),
       [get, allowed, allowed_text](Scenario& s, const YAML::Node& n) {
         if (!n.IsScalar()) throw ConfigError("expected a string");
         const std::string v = n.Scalar();
         if (!allowed.empty()) {
           bool ok = false;
           for (const auto& a : allowed) ok = ok || a == v;
           if (!ok) {
             throw ConfigError("unknown value '" + printable(v) + "' (expected " + allowed_text +
                               ")");
           }
         }
         get(s) = v;
       },
       [get](const Scenario& s, YAML::Emitter& e) { e << get(const_cast<Scenario&>(s)); }});
}

template <class Get>
void add_vector(Keys& keys, const char* name, Get get, Range r, const char* doc) {
  keys.push_back({name, std::string(doc) + " each in " + range_text(r),
                  [get, r](Scenario& s, const YAML::Node& n) {
                    auto& field = get(s);
                    if (!n.IsSequence() || n.size() != field.size()) {
                      throw ConfigError("expected a list of " + std::to_string(field.size()) +
                                        " numbers");
                    }
                    for (std::size_t i = 0; i < field.size(); ++i) field[i] = to_number(n[i], r);
                  },
                  [get](const Scenario& s, YAML::Emitter& e) {
                    e << YAML::Flow << YAML::BeginSeq;
                    for (double v : get(const_cast<Scenario&>(s))) e << v;
                    e << YAML::EndSeq;
                  }});
}

#define RG_FIELD(expr) \
  [](Scenario & s) -> auto& { return s.expr; }

Keys make_keys() {
  Keys k;
  add_count(k, "seed", RG_FIELD(seed), {0, 9.0e15}, "master seed; trial seeds derive from it");

  add_string(k, "model.scene", RG_FIELD(model.scene), {},
             "MJCF scene (robot + environment), relative to the repo root or absolute");
  add_number(k, "model.timestep", RG_FIELD(model.timestep), {1e-5, 1e-3}, "physics step [s]");
  add_bool(k, "sim.wire_codecs", RG_FIELD(sim.wire_codecs),
           "sim backend: commands and readings through the CAN codecs (hw/ quantization)");

  add_number(k, "rates.arm_pd_hz", RG_FIELD(rates.arm_pd_hz), {10, 1e5}, "arm PD rate [Hz]");
  add_number(k, "rates.finger_pd_hz", RG_FIELD(rates.finger_pd_hz), {10, 1e5},
             "finger PD rate [Hz]");
  add_number(k, "rates.sensor_hz", RG_FIELD(rates.sensor_hz), {1, 1e5},
             "ToF + fingertip sample rate [Hz]");
  add_number(k, "rates.controller_hz", RG_FIELD(rates.controller_hz), {1, 1e5},
             "reflex controller rate [Hz]");

  add_number(k, "sensors.tof_max_range", RG_FIELD(sensors.tof_max_range), {0.01, 2.0},
             "ToF max range; a miss reads it [m]");
  add_number(k, "sensors.tof_noise_std", RG_FIELD(sensors.tof_noise_std), {0, 0.1},
             "ToF Gaussian noise [m]");
  add_number(k, "sensors.tof_latency", RG_FIELD(sensors.tof_latency), {0, 0.5}, "ToF latency [s]");
  add_number(k, "sensors.force_noise_std", RG_FIELD(sensors.force_noise_std), {0, 10},
             "fingertip force noise per component [N]");
  add_number(k, "sensors.force_latency", RG_FIELD(sensors.force_latency), {0, 0.5},
             "fingertip sensor latency [s]");
  add_number(k, "sensors.contact_force_floor", RG_FIELD(sensors.contact_force_floor), {0, 10},
             "normal force below which a tip reports no contact [N]");

  add_number(k, "faults.tof_dropout", RG_FIELD(faults.tof_dropout), {0, 1},
             "probability per ToF sample and channel that it reads max range");
  add_count(k, "faults.tof_stuck_channel", RG_FIELD(faults.tof_stuck_channel), {-1, 6},
            "ToF channel (eq. 2 order, 0..6) that freezes at faults.tof_stuck_time; -1 none");
  add_number(k, "faults.tof_stuck_time", RG_FIELD(faults.tof_stuck_time), {0, 600},
             "when the stuck ToF channel starts repeating its last reading [s]");
  add_number(k, "faults.tof_spike_prob", RG_FIELD(faults.tof_spike_prob), {0, 1},
             "probability per ToF sample and channel of a spike");
  add_number(k, "faults.tof_spike_size", RG_FIELD(faults.tof_spike_size), {0, 2},
             "ToF spike magnitude, random sign [m]");
  add_number(k, "faults.tof_extra_latency", RG_FIELD(faults.tof_extra_latency), {0, 1},
             "ToF latency added to sensors.tof_latency [s]");
  add_number(k, "faults.force_bias", RG_FIELD(faults.force_bias), {-20, 20},
             "bias added to both fingertips' normal force [N]");
  add_number(k, "faults.force_noise_std", RG_FIELD(faults.force_noise_std), {0, 10},
             "extra fingertip force noise per component [N]");
  add_string(k, "faults.dead_tip", RG_FIELD(faults.dead_tip), {"none", "left", "right"},
             "fingertip sensor that reads zero force and no contact");

  add_number(k, "scene.surface_z", RG_FIELD(scene.surface_z), {-10, 10},
             "height of the surface the object rests on [m]");
  add_number(
      k, "scene.surface_friction", RG_FIELD(scene.surface_friction), {0, 2},
      "sliding friction of the support surfaces (world geoms of priority 2: table top, shelf "
      "board, bin) against every object; 0 keeps the model's");

  add_string(k, "object.kind", RG_FIELD(object.kind), {"cup", "apple", "can", "bowl", "coffee"},
             "object model, models/objects/<kind>.xml");
  add_vector(k, "object.offset", RG_FIELD(object.offset), {-1, 1},
             "object displacement from task.target_xy, world x/y [m]");
  add_number(k, "object.yaw", RG_FIELD(object.yaw), {-10, 10}, "object yaw about world z [rad]");
  add_number(k, "object.mass", RG_FIELD(object.mass), {0, 20},
             "object mass [kg]; 0 keeps the model file's");
  add_number(k, "object.friction", RG_FIELD(object.friction), {0, 5},
             "sliding friction; 0 keeps the model file's");
  add_number(k, "object.scale", RG_FIELD(object.scale), {0.2, 5},
             "uniform scale of the object geometry");

  add_number(k, "variation.placement", RG_FIELD(variation.placement), {0, 0.05},
             "seeded per trial: object x and y each uniform in +-this about the cell [m]");
  add_number(k, "variation.yaw_deg", RG_FIELD(variation.yaw_deg), {0, 180},
             "seeded per trial: object yaw uniform in +-this about object.yaw [deg]");

  add_vector(k, "arm.kp", RG_FIELD(arm.kp), {0, 5000}, "arm joint stiffness j1..j7 [N m/rad]");
  add_vector(k, "arm.kd", RG_FIELD(arm.kd), {0, 500}, "arm joint damping j1..j7 [N m s/rad]");
  add_bool(k, "arm.gravity_compensation", RG_FIELD(arm.gravity_compensation),
           "feed-forward gravity torques from the controller's own model");
  add_vector(k, "arm.home_palm", RG_FIELD(arm.home_palm), {-5, 5},
             "palm position at the start of a run, world [m]");
  add_number(k, "arm.home_yaw", RG_FIELD(arm.home_yaw), {-3.2, 3.2},
             "palm heading about world z at the start of a run (the palm horizontal) [rad]");

  add_number(k, "finger.kp_abd", RG_FIELD(finger.kp_abd), {0, 100},
             "abduction stiffness [N m/rad]");
  add_number(k, "finger.kp_flex", RG_FIELD(finger.kp_flex), {0, 100},
             "flexion stiffness [N m/rad]");
  add_number(k, "finger.kd", RG_FIELD(finger.kd), {0, 10}, "finger damping [N m s/rad]");

  add_string(k, "controller.kind", RG_FIELD(controller.kind), {"baseline", "partial", "full"},
             "which controller `run` uses");

  add_number(k, "reflex.d_out_thresh", RG_FIELD(reflex.d_out_thresh), {0, 1},
             "Table I: outward field activation = nominal distance [m]");
  add_number(k, "reflex.d_fwd_thresh", RG_FIELD(reflex.d_fwd_thresh), {0, 1},
             "Table I: forward field activation = nominal distance [m]");
  add_number(k, "reflex.d_in_thresh", RG_FIELD(reflex.d_in_thresh), {0, 1},
             "Table I: inward field activation distance [m]");
  add_number(k, "reflex.d_in_des", RG_FIELD(reflex.d_in_des), {0, 1},
             "Table I: inward field nominal distance [m]");
  add_number(k, "reflex.k_out", RG_FIELD(reflex.k_out), {0, 1e4}, "Table I: K_out [N/m]");
  add_number(k, "reflex.k_fwd", RG_FIELD(reflex.k_fwd), {0, 1e4}, "Table I: K_forward [N/m]");
  add_number(k, "reflex.k_in", RG_FIELD(reflex.k_in), {0, 1e4}, "Table I: K_in [N/m]");
  add_number(k, "reflex.d_near", RG_FIELD(reflex.d_near), {0, 1}, "Table I: d_near [m]");
  add_number(k, "reflex.d_far", RG_FIELD(reflex.d_far), {0, 1}, "Table I: d_far [m]");
  add_number(k, "reflex.d_occlude", RG_FIELD(reflex.d_occlude), {0, 1}, "Table I: d_occlude [m]");
  add_number(k, "reflex.theta_close_deg", RG_FIELD(reflex.theta_close_deg), {0, 180},
             "eq. (6): fingertip angle below which a finger has wrapped [deg] (90 = straight)");
  add_number(k, "reflex.gamma_a_deg", RG_FIELD(reflex.gamma_a_deg), {0, 90},
             "Table I: antipodal angle threshold [deg]");
  add_number(k, "reflex.r_power", RG_FIELD(reflex.r_power), {0, 1},
             "Table I: re-grasping radius threshold [m]");
  add_number(k, "reflex.gamma_v", RG_FIELD(reflex.gamma_v), {0, 10},
             "Table I: grasp success fingertip speed [m/s]");
  add_number(k, "reflex.gamma_f", RG_FIELD(reflex.gamma_f), {0, 100},
             "Table I: grasp success normal force [N]");
  add_number(k, "reflex.t_fail", RG_FIELD(reflex.t_fail), {0, 60},
             "Table I: grasp termination time [s]");
  add_number(k, "reflex.field_kp_scale", RG_FIELD(reflex.field_kp_scale), {0, 1},
             "flexion stiffness multiplier while a field acts");
  add_number(k, "reflex.tip_damping", RG_FIELD(reflex.tip_damping), {0, 100},
             "Cartesian fingertip damping while a field acts [N s/m]");

  add_number(k, "grasp.squeeze_force", RG_FIELD(grasp.squeeze_force), {0, 50},
             "closing force per fingertip [N]");
  add_number(k, "grasp.hold_stiffness", RG_FIELD(grasp.hold_stiffness), {0, 1e4},
             "Cartesian stiffness keeping a closing tip on its line [N/m]");
  add_number(k, "grasp.min_close_time", RG_FIELD(grasp.min_close_time), {0, 10},
             "closing time before a re-grasp may be planned [s]");
  add_number(k, "grasp.baseline_close_time", RG_FIELD(grasp.baseline_close_time), {0, 10},
             "the baseline's closing time before it lifts [s]");
  add_count(k, "grasp.max_regrasps", RG_FIELD(grasp.max_regrasps), {0, 8}, "re-grasps per attempt");
  add_number(k, "grasp.regrasp_move_time", RG_FIELD(grasp.regrasp_move_time), {0.01, 10},
             "duration of one re-grasp finger motion [s]");
  add_number(k, "grasp.regrasp_clearance", RG_FIELD(grasp.regrasp_clearance), {0, 0.1},
             "gap left between tip and object before re-squeezing [m]");
  add_number(k, "grasp.pull_depth", RG_FIELD(grasp.pull_depth), {0, 0.2},
             "object depth in the hand a pull re-grasp draws it to [m]");
  add_number(k, "grasp.power_wrap_deg", RG_FIELD(grasp.power_wrap_deg), {0, 90},
             "how far past the widest point a power grasp wraps [deg]");

  add_number(k, "pose.baseline_object_width", RG_FIELD(pose.baseline_object_width), {0, 0.3},
             "object width the baseline is given [m]");
  add_number(k, "pose.baseline_clearance", RG_FIELD(pose.baseline_clearance), {0, 0.2},
             "added to the baseline's fingertip gap [m]");
  add_number(k, "pose.reflex_gap", RG_FIELD(pose.reflex_gap), {0, 0.3},
             "fingertip surface gap of the reflex controllers' wide pose [m]");
  add_number(k, "pose.tip_x", RG_FIELD(pose.tip_x), {0.05, 0.2},
             "fingertip centres ahead of the palm in the nominal poses [m]");

  add_vector(k, "task.target_xy", RG_FIELD(task.target_xy), {-5, 5},
             "nominal grasp location (object centre), world [m]");
  add_vector(k, "task.place_xy", RG_FIELD(task.place_xy), {-5, 5},
             "place location (object centre), world [m]");
  add_number(k, "task.approach_yaw", RG_FIELD(task.approach_yaw), {-3.2, 3.2},
             "approach heading about world z [rad]");
  add_number(k, "task.grasp_depth", RG_FIELD(task.grasp_depth), {0, 0.3},
             "palm -> object centre at the grasp target [m]");
  add_number(k, "task.approach_distance", RG_FIELD(task.approach_distance), {0, 1},
             "length of the straight final approach [m]");
  add_number(k, "task.approach_speed", RG_FIELD(task.approach_speed), {0.01, 5},
             "peak palm speed on the final approach [m/s]");
  add_number(k, "task.speed", RG_FIELD(task.speed), {0.01, 5}, "peak palm speed elsewhere [m/s]");
  add_number(k, "task.acceleration", RG_FIELD(task.acceleration), {0.01, 50},
             "peak palm acceleration [m/s^2]");
  add_number(k, "task.lift_height", RG_FIELD(task.lift_height), {0, 1}, "lift height [m]");
  add_number(k, "task.transport_blend", RG_FIELD(task.transport_blend), {0, 1},
             "overlap of the carry's moves at its via points (0: stop at each) [fraction]");
  add_number(k, "task.release_time", RG_FIELD(task.release_time), {0, 10},
             "hand opening time at the place location [s]");
  add_number(k, "task.retract_distance", RG_FIELD(task.retract_distance), {0, 1},
             "withdrawal after release [m]");
  add_number(k, "task.set_down_tolerance", RG_FIELD(task.set_down_tolerance), {0, 1},
             "success: object rests within this (xy) of where the release began [m]");
  add_number(k, "task.upright_tolerance_deg", RG_FIELD(task.upright_tolerance_deg), {0, 90},
             "success: object left standing within this tilt [deg]");
  add_number(k, "task.time_limit", RG_FIELD(task.time_limit), {0.1, 600},
             "simulated time limit per trial [s]");

  add_number(k, "grid.step", RG_FIELD(grid.step), {0.001, 0.2}, "grid cell size [m]");
  add_vector(k, "grid.x_range", RG_FIELD(grid.x_range), {-1, 1},
             "[min, max] object offset along world x the grid spans [m]");
  add_vector(k, "grid.y_range", RG_FIELD(grid.y_range), {-1, 1},
             "[min, max] object offset along world y the grid spans [m]");
  add_string(k, "grid.controllers", RG_FIELD(grid.controllers), {},
             "comma-separated controllers of the study (baseline,partial,full)");

  add_count(k, "clutter.count", RG_FIELD(clutter.count), {1, 15},
            "objects put on the shelf at the start and at each refill");
  add_count(k, "clutter.refill_below", RG_FIELD(clutter.refill_below), {0, 15},
            "the shelf is refilled when fewer objects remain on it");
  add_count(k, "clutter.pool_per_kind", RG_FIELD(clutter.pool_per_kind), {1, 8},
            "copies of each object kind in the model");
  add_string(k, "clutter.kinds", RG_FIELD(clutter.kinds), {},
             "comma-separated object kinds put on the shelf (apple,coffee,cup,can,bowl)");
  add_vector(k, "clutter.region_x", RG_FIELD(clutter.region_x), {-2, 2},
             "[min, max] world x of the object centres on the shelf [m]");
  add_vector(k, "clutter.region_y", RG_FIELD(clutter.region_y), {-2, 2},
             "[min, max] world y of the object centres on the shelf [m]");
  add_number(k, "clutter.touch_probability", RG_FIELD(clutter.touch_probability), {0, 1},
             "probability a new object is put against one already on the shelf");
  add_count(k, "clutter.attempts", RG_FIELD(clutter.attempts), {0, 100000},
            "grasp attempts per run (--attempts)");
  add_count(k, "clutter.episode_attempts", RG_FIELD(clutter.episode_attempts), {1, 100000},
            "attempts per seeded scene; scenes are what --jobs runs in parallel");
  add_count(k, "clutter.max_object_failures", RG_FIELD(clutter.max_object_failures), {1, 100},
            "an object failed this often is taken off the shelf");
  add_count(k, "clutter.max_empty_captures", RG_FIELD(clutter.max_empty_captures), {1, 100},
            "images in a row without a detection end a scene");
  add_number(k, "clutter.miss_rate", RG_FIELD(clutter.miss_rate), {0, 1},
             "detector: probability a visible object is not reported");
  add_number(k, "clutter.false_positives", RG_FIELD(clutter.false_positives), {0, 20},
             "detector: mean spurious boxes per image");
  add_number(k, "clutter.box_jitter_px", RG_FIELD(clutter.box_jitter_px), {0, 100},
             "detector: std of each box edge [px]");
  add_count(k, "clutter.min_pixels", RG_FIELD(clutter.min_pixels), {1, 1e6},
            "detector: objects with fewer visible pixels are not detected");
  add_number(k, "clutter.depth_trim", RG_FIELD(clutter.depth_trim), {0, 0.49},
             "fraction of the box's depth values dropped at each end");
  add_bool(k, "clutter.centre_from_top", RG_FIELD(clutter.centre_from_top),
           "target x, y from the top surface's centroid instead of the paper's mean (planner)");
  add_bool(k, "clutter.depth_noise", RG_FIELD(clutter.depth_noise), "D435i-like depth noise");
  add_string(k, "clutter.camera", RG_FIELD(clutter.camera), {}, "model camera of the planner");
  add_bool(k, "clutter.top_down", RG_FIELD(clutter.top_down),
           "grasp the top_down_classes from above, closing under their rim (beyond the paper)");
  add_string(k, "clutter.top_down_classes", RG_FIELD(clutter.top_down_classes), {},
             "comma-separated classes grasped from above (wide, low objects)");
  add_number(k, "clutter.top_down_depth", RG_FIELD(clutter.top_down_depth), {0, 0.1},
             "from above: the tips close this far below the object's top [m]");
  add_number(k, "clutter.settle_time", RG_FIELD(clutter.settle_time), {0, 10},
             "simulated after each attempt and refill [s]");
  add_number(k, "clutter.min_gap", RG_FIELD(clutter.min_gap), {0, 0.3},
             "smallest gap between objects not put against each other [m]");
  add_number(k, "clutter.retry_radius", RG_FIELD(clutter.retry_radius), {0, 0.2},
             "a target this close to one that failed is a retry: the approach turns [m]");

  // the real robot (hw/README.md "Configuration"); checked by the hw layer, which knows the
  // versions
  add_string(k, "hw.drive_firmware", RG_FIELD(hw.drive_firmware), {},
             "arm drives j1..j7: motorcontrol firmware version each runs, comma-separated "
             "(90061ee|63b3d11|08bfade)");
  add_vector(k, "hw.drive_i_max", RG_FIELD(hw.drive_i_max), {0, 200},
             "arm drives j1..j7: I_MAX in flash [A] (0: not configured)");
  add_vector(k, "hw.drive_kt", RG_FIELD(hw.drive_kt), {0, 10},
             "arm drives j1..j7: KT in flash [N m/A] (0: not configured)");
  add_vector(k, "hw.drive_gr", RG_FIELD(hw.drive_gr), {0, 1000},
             "arm drives j1..j7: GR in flash, the gear ratio (0: not configured)");
  add_vector(k, "hw.drive_kd_max", RG_FIELD(hw.drive_kd_max), {0, 1000},
             "arm drives j1..j7: KD_MAX in flash [N m s/rad] (firmware default 5)");
  add_string(k, "hw.board_firmware", RG_FIELD(hw.board_firmware), {"eb563df"},
             "gripper board: MIT-ICL_DXL_Board firmware layout");
  add_bool(k, "hw.board_wrist_bus", RG_FIELD(hw.board_wrist_bus),
           "gripper board: Dynamixel bus 4 (wrist roll) in use");
  add_number(k, "hw.board_state_hz", RG_FIELD(hw.board_state_hz), {1, 5000},
             "gripper board: rate of its state timer [Hz]");
  return k;
}

#undef RG_FIELD

}  // namespace

const std::vector<ScenarioKey>& scenario_keys() {
  static const Keys keys = make_keys();
  return keys;
}

const ScenarioKey* find_scenario_key(std::string_view name) {
  for (const auto& k : scenario_keys()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

bool is_scenario_section(std::string_view prefix) {
  for (const auto& k : scenario_keys()) {
    if (k.name.size() > prefix.size() && k.name.compare(0, prefix.size(), prefix) == 0 &&
        k.name[prefix.size()] == '.') {
      return true;
    }
  }
  return false;
}

}  // namespace rg
