#include "scenario/scenario_schema.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>
#include <type_traits>

#include "control/controller_table.h"
#include "core/error.h"
#include "scenario/list_value.h"

namespace rg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// how the doc of every interval key begins (SectionKeys::numbers checks its order)
constexpr std::string_view kIntervalDoc = "[min, max]";

struct Range {
  double lo = -kInf;
  double hi = kInf;
};

std::string range_text(Range r) {
  return "[" + short_number(r.lo) + ", " + short_number(r.hi) + "]";
}

double to_number(const YAML::Node& node, Range r) {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v)) {
    const std::string got = node.IsScalar()     ? "'" + printable(node.Scalar()) + "'"
                            : node.IsSequence() ? "a list"
                            : node.IsMap()      ? "a map"
                                                : "no value";
    throw ConfigError("expected a number, got " + got);
  }
  if (!std::isfinite(v)) throw ConfigError("value must be finite");
  if (v < r.lo || v > r.hi) {
    throw ConfigError("value " + printable(node.Scalar()) + " is out of range " + range_text(r));
  }
  return v;
}

// The degree value a user would have written for `rad`: the shortest decimal that converts back
// to exactly `rad`, so the effective-scenario dump (80, not 79.999999999999986) loads back to the
// same bits.
double degrees_of(double rad) {
  const double deg = rad / kDeg;
  for (int digits = 1; digits <= 17; ++digits) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.*g", digits, deg);
    const double candidate = std::strtod(text, nullptr);
    if (candidate * kDeg == rad) return candidate;
  }
  double below = deg, above = deg;
  for (int step = 0; step < 8; ++step) {
    below = std::nextafter(below, -kInf);
    above = std::nextafter(above, kInf);
    if (below * kDeg == rad) return below;
    if (above * kDeg == rad) return above;
  }
  return deg;
}

std::vector<std::string> to_list(const YAML::Node& node, const std::vector<std::string>& allowed) {
  if (node.IsScalar()) return parse_list(node.Scalar(), allowed);
  if (!node.IsSequence()) throw ConfigError("expected a comma-separated list, e.g. a,b");
  std::vector<std::string> entries;
  for (const auto& item : node) {
    if (!item.IsScalar()) throw ConfigError("expected a list of names, got a nested list/map");
    entries.push_back(item.Scalar());
  }
  check_list(entries, allowed);
  return entries;
}

using Keys = std::vector<ScenarioKey>;

// The keys of one section of the scenario ("reflex", "task", ...): each registered once with a
// pointer to the member it fills (a member of the section's struct or of a struct it extends),
// its unit, range and doc.
template <class Section>
class SectionKeys {
 public:
  using Of = Section& (*)(Scenario&);
  SectionKeys(Keys& keys, std::string section, Of of)
      : keys_(keys), section_(std::move(section)), of_(of) {}

  template <class Member>
  void number(const char* name, Member field, const char* unit, Range r, const char* doc) {
    add(
        name, unit, describe(doc, unit, " " + range_text(r)),
        [field, r](Section& s, const YAML::Node& n) { s.*field = to_number(n, r); },
        [field](const Section& s, YAML::Emitter& e) { e << s.*field; }, r);
  }

  // written in degrees, held in radians (the controller's unit)
  template <class Member>
  void degrees(const char* name, Member field, Range r, const char* doc) {
    add(
        name, "deg", describe(doc, "deg", " " + range_text(r)),
        [field, r](Section& s, const YAML::Node& n) { s.*field = to_number(n, r) * kDeg; },
        [field](const Section& s, YAML::Emitter& e) { e << degrees_of(s.*field); }, r);
  }

  template <class Member>
  void count(const char* name, Member field, Range r, const char* doc) {
    add(
        name, "", describe(doc, "", " " + range_text(r)),
        [field, r](Section& s, const YAML::Node& n) {
          const double v = to_number(n, r);
          if (v != std::floor(v)) throw ConfigError("expected an integer");
          s.*field = static_cast<std::remove_reference_t<decltype(s.*field)>>(v);
        },
        [field](const Section& s, YAML::Emitter& e) { e << s.*field; });
  }

  template <class Member>
  void flag(const char* name, Member field, const char* doc) {
    add(
        name, "", describe(doc, "", " (true|false)"),
        [field](Section& s, const YAML::Node& n) {
          bool v = false;
          if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
            throw ConfigError("expected true or false");
          }
          s.*field = v;
        },
        [field](const Section& s, YAML::Emitter& e) { e << s.*field; });
  }

  // `allowed` empty: any string
  template <class Member>
  void text(const char* name, Member field, std::vector<std::string> allowed, const char* doc) {
    text_from(
        name, field, [allowed] { return allowed; }, doc);
  }

  // the allowed values read when a value is checked, not when the schema was built: the
  // controller table can grow after it (control/controller_table.h, add_controller)
  template <class Member>
  void text_from(const char* name, Member field, std::function<std::vector<std::string>()> allowed,
                 const char* doc) {
    const std::vector<std::string> now = allowed();
    add(
        name, "", describe(doc, "", now.empty() ? "" : " (" + alternatives_text(now) + ")"),
        [field, allowed](Section& s, const YAML::Node& n) {
          if (!n.IsScalar()) throw ConfigError("expected a string");
          const std::string v = n.Scalar();
          const std::vector<std::string> values = allowed();
          if (!values.empty() && std::find(values.begin(), values.end(), v) == values.end()) {
            throw ConfigError("unknown value '" + printable(v) + "' (expected " +
                              alternatives_text(values) + ")");
          }
          s.*field = v;
        },
        [field](const Section& s, YAML::Emitter& e) { e << s.*field; });
  }

  // a file name without its extension ([a-z0-9_], 1-64 characters): a model the data root may
  // hold beyond the shipped ones (`examples`), so the model's own check reports a missing file
  template <class Member>
  void file_stem(const char* name, Member field, std::vector<std::string> examples,
                 const char* doc) {
    add(
        name, "", describe(doc, "", " (e.g. " + alternatives_text(examples) + ")"),
        [field](Section& s, const YAML::Node& n) {
          if (!n.IsScalar()) throw ConfigError("expected a string");
          const std::string v = n.Scalar();
          const bool shape =
              !v.empty() && v.size() <= 64 && std::all_of(v.begin(), v.end(), [](char c) {
                return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
              });
          if (!shape) {
            throw ConfigError("'" + printable(v) +
                              "' is not a model name; fix: lower-case letters, digits and '_' "
                              "(the file name without .xml)");
          }
          s.*field = v;
        },
        [field](const Section& s, YAML::Emitter& e) { e << s.*field; });
  }

  // a fixed-size std::array<double, N>; a key documented as "[min, max] ..." is an interval,
  // refused when reversed (one rule for every range key, so no reversed region goes unnoticed)
  template <class Member>
  void numbers(const char* name, Member field, const char* unit, Range r, const char* doc) {
    const bool interval = std::string_view(doc).rfind(kIntervalDoc, 0) == 0;
    add(
        name, unit, describe(doc, unit, " each in " + range_text(r)),
        [field, r, interval](Section& s, const YAML::Node& n) {
          auto& values = s.*field;
          if (!n.IsSequence() || n.size() != values.size()) {
            throw ConfigError("expected a list of " + std::to_string(values.size()) + " numbers");
          }
          std::remove_reference_t<decltype(values)> read{};
          for (std::size_t i = 0; i < values.size(); ++i) read[i] = to_number(n[i], r);
          if (interval && read.size() == 2 && read[0] > read[1]) {
            throw ConfigError("[" + short_number(read[0]) + ", " + short_number(read[1]) +
                              "] is reversed (min above max); fix: [" + short_number(read[1]) +
                              ", " + short_number(read[0]) + "]");
          }
          values = read;
        },
        [field](const Section& s, YAML::Emitter& e) {
          e << YAML::Flow << YAML::BeginSeq;
          for (double v : s.*field) e << v;
          e << YAML::EndSeq;
        });
  }

  // a std::vector<std::string>: comma-separated (or a YAML sequence), each entry checked against
  // `allowed` (when not empty)
  template <class Member>
  void list(const char* name, Member field, std::vector<std::string> allowed, const char* doc) {
    list_from(
        name, field, [allowed] { return allowed; }, doc);
  }

  // as above, `allowed` read when a value is checked (see text)
  template <class Member>
  void list_from(const char* name, Member field, std::function<std::vector<std::string>()> allowed,
                 const char* doc) {
    const std::vector<std::string> now = allowed();
    add(
        name, "",
        describe(doc, "",
                 now.empty() ? " (comma-separated)"
                             : " (comma-separated, each " + alternatives_text(now) + ")"),
        [field, allowed](Section& s, const YAML::Node& n) { s.*field = to_list(n, allowed()); },
        [field](const Section& s, YAML::Emitter& e) { e << join_list(s.*field); });
  }

 private:
  static std::string describe(const char* doc, const std::string& unit, const std::string& tail) {
    std::string d = doc;
    if (!unit.empty()) d += " [" + unit + "]";
    return d + tail;
  }

  template <class Set, class Emit>
  void add(const char* name, const char* unit, std::string doc, Set set, Emit emit,
           Range r = {std::numeric_limits<double>::quiet_NaN(),
                      std::numeric_limits<double>::quiet_NaN()}) {
    const Of of = of_;
    keys_.push_back(
        {section_.empty() ? std::string(name) : section_ + "." + name, std::move(doc), unit,
         [of, set](Scenario& s, const YAML::Node& n) { set(of(s), n); },
         [of, emit](const Scenario& s, YAML::Emitter& e) { emit(of(const_cast<Scenario&>(s)), e); },
         r.lo, r.hi});
  }

  Keys& keys_;
  std::string section_;
  Of of_;
};

#define RG_SECTION(member) \
  [](Scenario & sc) -> auto& { return sc.member; }

// models/objects/<kind>.xml, and the detector's class labels
const std::vector<std::string> kObjectKinds = {"cup", "apple", "can", "bowl", "coffee"};

void top_level_keys(Keys& k) {
  SectionKeys<Scenario> s(k, "", [](Scenario& sc) -> Scenario& { return sc; });
  s.count("seed", &Scenario::seed, {0, 9.0e15}, "master seed; trial seeds derive from it");
}

void model_keys(Keys& k) {
  SectionKeys<ModelConfig> s(k, "model", RG_SECTION(model));
  s.text("scene", &ModelConfig::scene, {},
         "MJCF scene (robot + environment), relative to the repo root or absolute");
  // up to 2.5 ms: MuJoCo needs a contact time constant of at least 2 steps, and the fingertips'
  // solref is 5 ms (models/platform.xml); docs/speed.md "Speed" has the 1 ms against 2 ms study
  s.number("timestep", &ModelConfig::timestep, "s", {1e-5, 2.5e-3}, "physics step");
}

void sim_keys(Keys& k) {
  SectionKeys<SimConfig> s(k, "sim", RG_SECTION(sim));
  s.flag("wire_codecs", &SimConfig::wire_codecs,
         "sim backend: commands and readings through the CAN codecs (hw/ quantization)");
}

void rates_keys(Keys& k) {
  SectionKeys<RatesConfig> s(k, "rates", RG_SECTION(rates));
  s.number("arm_pd_hz", &RatesConfig::arm_pd_hz, "Hz", {10, 1e5}, "arm PD rate");
  s.number("finger_pd_hz", &RatesConfig::finger_pd_hz, "Hz", {10, 1e5}, "finger PD rate");
  s.number("sensor_hz", &RatesConfig::sensor_hz, "Hz", {1, 1e5}, "ToF + fingertip sample rate");
  s.number("controller_hz", &RatesConfig::controller_hz, "Hz", {1, 1e5}, "reflex controller rate");
}

void sensor_keys(Keys& k) {
  using C = SensorConfig;
  SectionKeys<C> s(k, "sensors", RG_SECTION(sensors));
  s.number("tof_max_range", &C::tof_max_range, "m", {0.01, 2.0}, "ToF max range; a miss reads it");
  s.number("tof_noise_std", &C::tof_noise_std, "m", {0, 0.1}, "ToF Gaussian noise");
  s.number("tof_latency", &C::tof_latency, "s", {0, 0.5}, "ToF latency");
  s.number("force_noise_std", &C::force_noise_std, "N", {0, 10},
           "fingertip force noise per component");
  s.number("force_latency", &C::force_latency, "s", {0, 0.5}, "fingertip sensor latency");
  s.number("contact_force_floor", &C::contact_force_floor, "N", {0, 10},
           "normal force below which a tip reports no contact");
}

void fault_keys(Keys& k) {
  using C = SensorFaultConfig;
  SectionKeys<C> s(k, "faults", RG_SECTION(faults));
  s.number("tof_dropout", &C::tof_dropout, "", {0, 1},
           "probability per ToF sample and channel that it reads max range");
  s.count("tof_stuck_channel", &C::tof_stuck_channel, {-1, 6},
          "ToF channel (eq. 2 order, 0..6) that freezes at faults.tof_stuck_time; -1 none");
  s.number("tof_stuck_time", &C::tof_stuck_time, "s", {0, 600},
           "when the stuck ToF channel starts repeating its last reading");
  s.number("tof_spike_prob", &C::tof_spike_prob, "", {0, 1},
           "probability per ToF sample and channel of a spike");
  s.number("tof_spike_size", &C::tof_spike_size, "m", {0, 2}, "ToF spike magnitude, random sign");
  s.number("tof_extra_latency", &C::tof_extra_latency, "s", {0, 1},
           "ToF latency added to sensors.tof_latency");
  s.number("force_bias", &C::force_bias, "N", {-20, 20},
           "bias added to both fingertips' normal force");
  s.number("force_noise_std", &C::force_noise_std, "N", {0, 10},
           "extra fingertip force noise per component");
  s.text("dead_tip", &C::dead_tip, {"none", "left", "right"},
         "fingertip sensor that reads zero force and no contact");
}

void scene_keys(Keys& k) {
  SectionKeys<SceneConfig> s(k, "scene", RG_SECTION(scene));
  s.number("surface_z", &SceneConfig::surface_z, "m", {-10, 10},
           "height of the surface the object rests on");
  s.number("surface_friction", &SceneConfig::surface_friction, "", {0, 2},
           "sliding friction of the support surfaces (world geoms of priority 2: table top, shelf "
           "board, bin) against every object; 0 keeps the model's");
}

void object_keys(Keys& k) {
  using C = ObjectConfig;
  SectionKeys<C> s(k, "object", RG_SECTION(object));
  s.file_stem("kind", &C::kind, kObjectKinds,
              "object model, models/objects/<kind>.xml (your own: add its file there)");
  s.numbers("offset", &C::offset, "m", {-1, 1},
            "object displacement from task.target_xy, world x/y");
  s.number("yaw", &C::yaw, "rad", {-10, 10}, "object yaw about world z");
  s.number("mass", &C::mass, "kg", {0, 20}, "object mass; 0 keeps the model file's");
  s.number("friction", &C::friction, "", {0, 5}, "sliding friction; 0 keeps the model file's");
  s.number("scale", &C::scale, "", {0.2, 5}, "uniform scale of the object geometry");
}

void variation_keys(Keys& k) {
  SectionKeys<VariationConfig> s(k, "variation", RG_SECTION(variation));
  s.number("placement", &VariationConfig::placement, "m", {0, 0.05},
           "seeded per trial: object x and y each uniform in +-this about the cell");
  s.number("yaw_deg", &VariationConfig::yaw_deg, "deg", {0, 180},
           "seeded per trial: object yaw uniform in +-this about object.yaw");
}

void arm_keys(Keys& k) {
  using C = ArmConfig;
  SectionKeys<C> s(k, "arm", RG_SECTION(arm));
  s.numbers("kp", &C::kp, "N m/rad", {0, 5000}, "arm joint stiffness j1..j7");
  s.numbers("kd", &C::kd, "N m s/rad", {0, 500}, "arm joint damping j1..j7");
  s.flag("gravity_compensation", &C::gravity_compensation,
         "feed-forward gravity torques from the controller's own model");
  s.numbers("home_palm", &C::home_palm, "m", {-5, 5}, "palm position at the start of a run, world");
  s.number("home_yaw", &C::home_yaw, "rad", {-3.2, 3.2},
           "palm heading about world z at the start of a run (the palm horizontal)");
}

void finger_keys(Keys& k) {
  SectionKeys<FingerGains> s(k, "finger", RG_SECTION(finger));
  s.number("kp_abd", &FingerGains::kp_abd, "N m/rad", {0, 100}, "abduction stiffness");
  s.number("kp_flex", &FingerGains::kp_flex, "N m/rad", {0, 100}, "flexion stiffness");
  s.number("kd", &FingerGains::kd, "N m s/rad", {0, 10}, "finger damping");
}

void controller_keys(Keys& k) {
  SectionKeys<ControllerConfig> s(k, "controller", RG_SECTION(controller));
  s.text_from("kind", &ControllerConfig::kind, controller_names, "which controller `run` uses");
}

void reflex_keys(Keys& k) {
  using P = ReflexParams;
  SectionKeys<P> s(k, "reflex", RG_SECTION(reflex));
  s.number("d_out_thresh", &P::d_out_thresh, "m", {0, 1},
           "Table I: outward field activation = nominal distance");
  s.number("d_fwd_thresh", &P::d_fwd_thresh, "m", {0, 1},
           "Table I: forward field activation = nominal distance");
  s.number("d_in_thresh", &P::d_in_thresh, "m", {0, 1},
           "Table I: inward field activation distance");
  s.number("d_in_des", &P::d_in_des, "m", {0, 1}, "Table I: inward field nominal distance");
  s.number("k_out", &P::k_out, "N/m", {0, 1e4}, "Table I: K_out");
  s.number("k_fwd", &P::k_fwd, "N/m", {0, 1e4}, "Table I: K_forward");
  s.number("k_in", &P::k_in, "N/m", {0, 1e4}, "Table I: K_in");
  s.number("d_near", &P::d_near, "m", {0, 1}, "Table I: d_near");
  s.number("d_far", &P::d_far, "m", {0, 1}, "Table I: d_far");
  s.number("d_occlude", &P::d_occlude, "m", {0, 1}, "Table I: d_occlude");
  s.degrees("theta_close_deg", &P::theta_close, {0, 180},
            "eq. (6): fingertip angle below which a finger has wrapped (90 = straight)");
  s.degrees("gamma_a_deg", &P::gamma_a, {0, 90}, "Table I: antipodal angle threshold");
  s.number("r_power", &P::r_power, "m", {0, 1}, "Table I: re-grasping radius threshold");
  s.number("gamma_v", &P::gamma_v, "m/s", {0, 10}, "Table I: grasp success fingertip speed");
  s.number("gamma_f", &P::gamma_f, "N", {0, 100}, "Table I: grasp success normal force");
  s.number("t_fail", &P::t_fail, "s", {0, 60}, "Table I: grasp termination time");
}

// the field's compliance is part of the reflex section of a scenario file
void compliance_keys(Keys& k) {
  SectionKeys<FieldCompliance> s(k, "reflex", RG_SECTION(compliance));
  s.number("field_kp_scale", &FieldCompliance::kp_scale, "", {0, 1},
           "flexion stiffness multiplier while a field acts");
  s.number("tip_damping", &FieldCompliance::tip_damping, "N s/m", {0, 100},
           "Cartesian fingertip damping while a field acts");
}

void grasp_keys(Keys& k) {
  using P = GraspParams;
  SectionKeys<P> s(k, "grasp", RG_SECTION(grasp));
  s.number("squeeze_force", &P::squeeze_force, "N", {0, 50}, "closing force per fingertip");
  s.number("hold_stiffness", &P::hold_stiffness, "N/m", {0, 1e4},
           "Cartesian stiffness keeping a closing tip on its line");
  s.number("min_close_time", &P::min_close_time, "s", {0, 10},
           "closing time before a re-grasp may be planned");
  s.number("baseline_close_time", &P::baseline_close_time, "s", {0, 10},
           "the baseline's closing time before it lifts");
  s.count("max_regrasps", &P::max_regrasps, {0, 8}, "re-grasps per attempt");
  s.flag("reaim_blocked", &P::reaim_blocked,
         "after a blocked finger's empty close, step the hand sideways to what it saw (beyond the "
         "paper)");
  s.number("regrasp_move_time", &P::regrasp_move_time, "s", {0.01, 10},
           "duration of one re-grasp finger motion");
}

// the re-grasp geometry is part of the grasp section of a scenario file
void regrasp_keys(Keys& k) {
  using G = RegraspGeometry;
  SectionKeys<G> s(k, "grasp", RG_SECTION(regrasp));
  s.number("regrasp_clearance", &G::clearance, "m", {0, 0.1},
           "gap left between tip and object before re-squeezing");
  s.number("pull_depth", &G::pull_depth, "m", {0, 0.2},
           "object depth in the hand a pull re-grasp draws it to");
  s.degrees("power_wrap_deg", &G::power_wrap, {0, 90},
            "how far past the widest point a power grasp wraps");
}

void pose_keys(Keys& k) {
  using C = NominalPoses;
  SectionKeys<C> s(k, "pose", RG_SECTION(pose));
  s.number("baseline_object_width", &C::baseline_object_width, "m", {0, 0.3},
           "object width the baseline is given");
  s.number("baseline_clearance", &C::baseline_clearance, "m", {0, 0.2},
           "added to the baseline's fingertip gap");
  s.number("reflex_gap", &C::reflex_gap, "m", {0, 0.3},
           "fingertip surface gap of the reflex controllers' wide pose");
  s.number("reflex_heading", &C::reflex_heading, "rad", {-1.5, 1.5},
           "distal links' heading in the wide pose (positive towards the other finger)");
  s.number("tip_x", &C::tip_x, "m", {0.05, 0.2},
           "fingertip centres ahead of the palm in the nominal poses");
}

void task_keys(Keys& k) {
  using C = TaskConfig;
  SectionKeys<C> s(k, "task", RG_SECTION(task));
  s.numbers("target_xy", &C::target_xy, "m", {-5, 5},
            "nominal grasp location (object centre), world");
  s.numbers("place_xy", &C::place_xy, "m", {-5, 5}, "place location (object centre), world");
  s.number("approach_yaw", &C::approach_yaw, "rad", {-3.2, 3.2}, "approach heading about world z");
  s.number("grasp_depth", &C::grasp_depth, "m", {0, 0.3},
           "palm -> object centre at the grasp target");
  s.number("approach_distance", &C::approach_distance, "m", {0, 1},
           "length of the straight final approach");
  s.number("approach_speed", &C::approach_speed, "m/s", {0.01, 5},
           "peak palm speed on the final approach");
  s.number("approach_acceleration", &C::approach_acceleration, "m/s^2", {0.01, 50},
           "peak palm acceleration on the final approach (at 2, a 0.25 m approach peaks at "
           "0.55 m/s whatever approach_speed asks)");
  // the transport's CartesianLimits: its v_max and a_max are keys, the yaw limits are the
  // controller's
  SectionKeys<CartesianLimits> transport(
      k, "task", [](Scenario& sc) -> CartesianLimits& { return sc.task.transport; });
  transport.number("speed", &CartesianLimits::v_max, "m/s", {0.01, 5}, "peak palm speed elsewhere");
  transport.number("acceleration", &CartesianLimits::a_max, "m/s^2", {0.01, 50},
                   "peak palm acceleration");
  s.number("lift_height", &C::lift_height, "m", {0, 1}, "lift height");
  s.number("transport_blend", &C::transport_blend, "fraction", {0, 1},
           "overlap of the carry's moves at its via points (0: stop at each)");
  s.number("release_time", &C::release_time, "s", {0, 10},
           "hand opening time at the place location");
  s.number("retract_distance", &C::retract_distance, "m", {0, 1}, "withdrawal after release");
  s.flag("start_at_pregrasp", &C::start_at_pregrasp,
         "a trial starts at rest at the pre-grasp (approach_distance behind the grasp pose), as "
         "if the arm had come from behind along the approach; else at arm.home_palm");
  s.number("set_down_tolerance", &C::set_down_tolerance, "m", {0, 1},
           "success: object rests within this (xy) of where the release began");
  s.number("upright_tolerance_deg", &C::upright_tolerance_deg, "deg", {0, 90},
           "success: object left standing within this tilt");
  s.number("time_limit", &C::time_limit, "s", {0.1, 600}, "simulated time limit per trial");
}

void grid_keys(Keys& k) {
  using C = GridConfig;
  SectionKeys<C> s(k, "grid", RG_SECTION(grid));
  s.number("step", &C::step, "m", {0.001, 0.2}, "grid cell size");
  s.numbers("x_range", &C::x_range, "m", {-1, 1},
            "[min, max] object offset along world x the grid spans");
  s.numbers("y_range", &C::y_range, "m", {-1, 1},
            "[min, max] object offset along world y the grid spans");
  s.list_from("controllers", &C::controllers, controller_names, "controllers of the study");
}

void clutter_keys(Keys& k) {
  using C = ClutterConfig;
  SectionKeys<C> s(k, "clutter", RG_SECTION(clutter));
  s.count("count", &C::count, {1, 15}, "objects put on the shelf at the start and at each refill");
  s.count("refill_below", &C::refill_below, {0, 15},
          "the shelf is refilled when fewer objects remain on it");
  s.count("pool_per_kind", &C::pool_per_kind, {1, 8}, "copies of each object kind in the model");
  s.list("kinds", &C::kinds, kObjectKinds, "object kinds put on the shelf");
  s.numbers("region_x", &C::region_x, "m", {-2, 2},
            "[min, max] world x of the object centres on the shelf");
  s.numbers("region_y", &C::region_y, "m", {-2, 2},
            "[min, max] world y of the object centres on the shelf");
  s.number("touch_probability", &C::touch_probability, "", {0, 1},
           "probability a new object is put against one already on the shelf");
  s.count("attempts", &C::attempts, {0, 100000}, "grasp attempts per run (--attempts)");
  s.count("episode_attempts", &C::episode_attempts, {1, 100000},
          "attempts per seeded scene; scenes are what --jobs runs in parallel");
  s.count("max_object_failures", &C::max_object_failures, {1, 100},
          "an object failed this often is taken off the shelf");
  s.count("max_empty_captures", &C::max_empty_captures, {1, 100},
          "images in a row without a detection end a scene");
  s.number("miss_rate", &C::miss_rate, "", {0, 1},
           "detector: probability a visible object is not reported");
  s.number("false_positives", &C::false_positives, "", {0, 20},
           "detector: mean spurious boxes per image");
  s.number("box_jitter_px", &C::box_jitter_px, "px", {0, 100}, "detector: std of each box edge");
  s.count("min_pixels", &C::min_pixels, {1, 1e6},
          "detector: objects with fewer visible pixels are not detected");
  s.number("depth_trim", &C::depth_trim, "", {0, 0.49},
           "fraction of the box's depth values dropped at each end");
  s.flag("centre_from_top", &C::centre_from_top,
         "target x, y from the top surface's centroid instead of the paper's mean (planner)");
  s.flag("depth_noise", &C::depth_noise, "D435i-like depth noise");
  s.text("camera", &C::camera, {}, "model camera of the planner");
  s.flag("top_down", &C::top_down,
         "grasp the top_down_classes from above, closing under their rim (beyond the paper)");
  s.list("top_down_classes", &C::top_down_classes, kObjectKinds,
         "classes grasped from above (wide, low objects)");
  s.number("top_down_depth", &C::top_down_depth, "m", {0, 0.1},
           "from above: the tips close this far below the object's top");
  s.number("settle_time", &C::settle_time, "s", {0, 10}, "simulated after each attempt and refill");
  s.number("min_gap", &C::min_gap, "m", {0, 0.3},
           "smallest gap between objects not put against each other");
  s.number("retry_radius", &C::retry_radius, "m", {0, 0.2},
           "a target this close to one that failed is a retry: the approach turns");
}

// the real robot (hw/README.md "Configuration"); checked by the hw layer, which knows the versions
void hw_keys(Keys& k) {
  using C = HwConfig;
  SectionKeys<C> s(k, "hw", RG_SECTION(hw));
  s.text("drive_firmware", &C::drive_firmware, {},
         "arm drives j1..j7: motorcontrol firmware version each runs, comma-separated "
         "(90061ee|63b3d11|08bfade)");
  s.numbers("drive_i_max", &C::drive_i_max, "A", {0, 200},
            "arm drives j1..j7: I_MAX in flash (0: not configured)");
  s.numbers("drive_kt", &C::drive_kt, "N m/A", {0, 10},
            "arm drives j1..j7: KT in flash (0: not configured)");
  s.numbers("drive_gr", &C::drive_gr, "", {0, 1000},
            "arm drives j1..j7: GR in flash, the gear ratio (0: not configured)");
  s.numbers("drive_kd_max", &C::drive_kd_max, "N m s/rad", {0, 1000},
            "arm drives j1..j7: KD_MAX in flash (firmware default 5)");
  s.text("board_firmware", &C::board_firmware, {"eb563df"},
         "gripper board: MIT-ICL_DXL_Board firmware layout");
  s.flag("board_wrist_bus", &C::board_wrist_bus,
         "gripper board: Dynamixel bus 4 (wrist roll) in use");
  s.number("board_state_hz", &C::board_state_hz, "Hz", {1, 5000},
           "gripper board: rate of its state timer");
  s.number("board_startup", &C::board_startup, "s", {0, 60},
           "gripper board: its start-up after the mode frame before it streams (eb563df: the "
           "Dynamixel set-up and its EEPROM writes, 8.1 s of HAL_Delay)");
}

#undef RG_SECTION

Keys make_keys() {
  Keys k;
  // the order is the effective-scenario dump's (scenario_to_yaml groups consecutive sections)
  for (auto* section :
       {top_level_keys, model_keys,      sim_keys,       rates_keys,   sensor_keys, fault_keys,
        scene_keys,     object_keys,     variation_keys, arm_keys,     finger_keys, controller_keys,
        reflex_keys,    compliance_keys, grasp_keys,     regrasp_keys, pose_keys,   task_keys,
        grid_keys,      clutter_keys,    hw_keys}) {
    section(k);
  }
  return k;
}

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
