#pragma once
// The registry of scenario keys: one entry per field of Scenario, with its type, unit, range and
// doc, registered once per section in scenario_schema.cc. YAML loading, --set overrides, the
// effective-scenario dump and `reflexgrasp keys` all walk this one list, and the controller gets
// the very structs the keys fill (make_controller_config), so a new parameter is added in exactly
// one place.

#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario.h"

namespace YAML {
class Node;
class Emitter;
}  // namespace YAML

namespace rg {

struct ScenarioKey {
  std::string name;  // dotted YAML path, e.g. "rates.controller_hz"
  std::string doc;   // one line: meaning, unit, allowed values
  std::string unit;  // of the YAML value: "m", "deg", ...; empty for a pure number or a non-number
  // parse `node` into the scenario; throws ConfigError with a message that says what is expected
  std::function<void(Scenario&, const YAML::Node&)> set;
  // write the current value (a scalar or a flow sequence)
  std::function<void(const Scenario&, YAML::Emitter&)> emit;
  // a number key's allowed range (in the YAML value's unit); NaN for every other key. `tune` bounds
  // its search inside it
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

const std::vector<ScenarioKey>& scenario_keys();
const ScenarioKey* find_scenario_key(std::string_view name);
// true when some key starts with `prefix.` (a YAML map that groups keys)
bool is_scenario_section(std::string_view prefix);

}  // namespace rg
