#pragma once
// The registry of scenario keys: one entry per field of Scenario, with its type, range and doc.
// YAML loading, --set overrides, the effective-scenario dump and `--help` all walk this one list,
// so a new parameter is added in exactly one place (scenario_schema.cc).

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
  // parse `node` into the scenario; throws ConfigError with a message that says what is expected
  std::function<void(Scenario&, const YAML::Node&)> set;
  // write the current value (a scalar or a flow sequence)
  std::function<void(const Scenario&, YAML::Emitter&)> emit;
  // a number key's allowed range (add_number); NaN for every other key. `tune` bounds its search
  // inside it
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

const std::vector<ScenarioKey>& scenario_keys();
const ScenarioKey* find_scenario_key(std::string_view name);
// true when some key starts with `prefix.` (a YAML map that groups keys)
bool is_scenario_section(std::string_view prefix);

}  // namespace rg
