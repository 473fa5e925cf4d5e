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
                      (node.IsScalar() ? node.Scalar() : "a list/map") + "'");
  }
  if (!std::isfinite(v)) throw ConfigError("value must be finite");
  if (v < r.lo || v > r.hi) {
    throw ConfigError("value " + node.Scalar() + " is out of range " + range_text(r));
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
       [get](const Scenario& s, YAML::Emitter& e) { e << get(const_cast<Scenario&>(s)); }});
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
             throw ConfigError("unknown value '" + v + "' (expected " + allowed_text + ")");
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

  add_number(k, "scene.surface_z", RG_FIELD(scene.surface_z), {-10, 10},
             "height of the surface the object rests on [m]");

  add_string(k, "object.kind", RG_FIELD(object.kind), {"cup", "apple", "can", "bowl", "coffee"},
             "object model, models/objects/<kind>.xml");
  add_vector(k, "object.xy", RG_FIELD(object.xy), {-5, 5}, "object centre, world x/y [m]");
  add_number(k, "object.yaw", RG_FIELD(object.yaw), {-10, 10}, "object yaw about world z [rad]");
  add_number(k, "object.mass", RG_FIELD(object.mass), {0, 20},
             "object mass [kg]; 0 keeps the model file's");
  add_number(k, "object.friction", RG_FIELD(object.friction), {0, 5},
             "sliding friction; 0 keeps the model file's");
  add_number(k, "object.scale", RG_FIELD(object.scale), {0.2, 5},
             "uniform scale of the object geometry");

  add_vector(k, "arm.kp", RG_FIELD(arm.kp), {0, 5000}, "arm joint stiffness j1..j7 [N m/rad]");
  add_vector(k, "arm.kd", RG_FIELD(arm.kd), {0, 500}, "arm joint damping j1..j7 [N m s/rad]");
  add_bool(k, "arm.gravity_compensation", RG_FIELD(arm.gravity_compensation),
           "feed-forward gravity torques from the controller's own model");
  add_vector(k, "arm.home_palm", RG_FIELD(arm.home_palm), {-5, 5},
             "palm position at the start of a run, world [m]");

  add_number(k, "finger.kp_abd", RG_FIELD(finger.kp_abd), {0, 100},
             "abduction stiffness [N m/rad]");
  add_number(k, "finger.kp_flex", RG_FIELD(finger.kp_flex), {0, 100},
             "flexion stiffness [N m/rad]");
  add_number(k, "finger.kd", RG_FIELD(finger.kd), {0, 10}, "finger damping [N m s/rad]");

  add_vector(k, "run.pregrasp", RG_FIELD(run.pregrasp), {-5, 5},
             "palm target of the single demo run, world [m]");
  add_number(k, "run.duration", RG_FIELD(run.duration), {0.01, 600}, "simulated time [s]");
  add_number(k, "run.move_time", RG_FIELD(run.move_time), {0.05, 60},
             "home -> pre-grasp duration [s]");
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
