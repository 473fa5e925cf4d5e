#include "scenario/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "scenario/scenario_schema.h"

namespace rg {
namespace {

std::string where(const std::string& origin, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return origin;
  return origin + ":" + std::to_string(m.line + 1);
}

// Walks a YAML map; every leaf must be a registered key, every inner map a section.
void apply_map(Scenario& s, const YAML::Node& map, const std::string& prefix,
               const std::string& origin) {
  std::set<std::string> seen;  // yaml-cpp keeps the last of duplicated keys without a word
  for (const auto& item : map) {
    if (!item.first.IsScalar()) {
      throw ConfigError(where(origin, item.first) + ": " + prefix +
                        "<key>: a key must be a plain name, not a list or map (see `reflexgrasp "
                        "keys`)");
    }
    const std::string name = prefix + item.first.Scalar();
    if (!seen.insert(name).second) {
      throw ConfigError(where(origin, item.first) + ": " + printable(name) +
                        ": given twice; fix: keep one of them");
    }

    const YAML::Node& value = item.second;
    if (const ScenarioKey* key = find_scenario_key(name)) {
      try {
        key->set(s, value);
      } catch (const ConfigError& e) {
        throw ConfigError(where(origin, value) + ": " + name + ": " + e.what());
      } catch (const YAML::Exception& e) {
        throw ConfigError(where(origin, value) + ": " + name + ": " + printable(e.msg, 200));
      }
    } else if (is_scenario_section(name)) {
      if (!value.IsMap()) {
        throw ConfigError(where(origin, value) + ": " + name +
                          ": expected a map of keys (see `reflexgrasp keys`)");
      }
      apply_map(s, value, name + ".", origin);
    } else {
      throw ConfigError(where(origin, item.first) + ": " + printable(name) +
                        ": unknown key (see `reflexgrasp keys` for the valid ones)");
    }
  }
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ":" + std::to_string(e.mark.line + 1) +
                      ": malformed YAML: " + printable(e.msg, 200));
  }
  Scenario s;
  if (root.IsNull()) return s;
  if (!root.IsMap()) throw ConfigError(origin + ": expected a YAML map of scenario keys");
  apply_map(s, root, "", origin);
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  // an empty file is the defaults, as an empty YAML document is
  Scenario s = parse_scenario(read_input_file(path, "--scenario", true), path);
  for (const auto& o : overrides) apply_override(s, o);
  validate_scenario(s, path);
  return s;
}

void apply_override(Scenario& s, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + printable(assignment) +
                      ": expected key=value, e.g. --set rates.controller_hz=1000");
  }
  const std::string name = assignment.substr(0, eq);
  const ScenarioKey* key = find_scenario_key(name);
  if (!key) {
    throw ConfigError("--set " + printable(name) +
                      ": unknown key (see `reflexgrasp keys` for the valid ones)");
  }
  try {
    key->set(s, YAML::Load(assignment.substr(eq + 1)));
  } catch (const ConfigError& e) {
    throw ConfigError("--set " + name + ": " + e.what());
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + name + ": malformed value: " + printable(e.msg, 200));
  }
}

void validate_scenario(const Scenario& s, const std::string& origin) {
  const double physics_hz = 1.0 / s.model.timestep;
  auto rate_ok = [&](double hz, const char* key) {
    if (hz > physics_hz * (1 + 1e-9)) {
      throw ConfigError(origin + ": " + key + ": " + std::to_string(hz) +
                        " Hz is faster than the physics step (" + std::to_string(physics_hz) +
                        " Hz); lower it or reduce model.timestep");
    }
  };
  rate_ok(s.rates.arm_pd_hz, "rates.arm_pd_hz");
  rate_ok(s.rates.finger_pd_hz, "rates.finger_pd_hz");
  rate_ok(s.rates.sensor_hz, "rates.sensor_hz");
  rate_ok(s.rates.controller_hz, "rates.controller_hz");
  for (const auto* range : {&s.grid.x_range, &s.grid.y_range}) {
    if ((*range)[0] > 0 || (*range)[1] < 0) {
      throw ConfigError(origin + ": grid." + (range == &s.grid.x_range ? "x_range" : "y_range") +
                        ": must contain 0 (the nominal location), e.g. [-0.1, 0.1]");
    }
  }
}

std::string scenario_to_yaml(const Scenario& s) {
  // group by section so the output reads like the input files
  YAML::Emitter e;
  e << YAML::BeginMap;
  std::string open_section;
  for (const auto& key : scenario_keys()) {
    const auto dot = key.name.find('.');
    const std::string section = dot == std::string::npos ? "" : key.name.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? key.name : key.name.substr(dot + 1);
    if (section != open_section) {
      if (!open_section.empty()) e << YAML::EndMap;
      if (!section.empty()) e << YAML::Key << section << YAML::Value << YAML::BeginMap;
      open_section = section;
    }
    e << YAML::Key << leaf << YAML::Value;
    key.emit(s, e);
  }
  if (!open_section.empty()) e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace rg
