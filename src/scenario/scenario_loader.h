#pragma once
// YAML <-> Scenario. Errors are ConfigError with "file:line: key: problem (fix)".

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace rg {

// Loads `path` over the defaults, then applies each "a.b=value" override in order.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
// Parses a YAML document from memory; `origin` names it in error messages.
Scenario parse_scenario(const std::string& yaml_text, const std::string& origin);
// One "a.b=value" override (value is YAML: 0.5, [1, 2, 3], full).
void apply_override(Scenario& scenario, const std::string& assignment);
// Cross-field checks (rates against the physics step, ...). Throws ConfigError.
void validate_scenario(const Scenario& scenario, const std::string& origin);
// A scenario a program built (a sweep's variant) as its own loader would accept it: written out
// and read back through the key registry (every key's range), then validate_scenario. Throws
// ConfigError "origin: key: problem".
void check_loadable(const Scenario& scenario, const std::string& origin);
// Every key with its effective value, as YAML a user can load again.
std::string scenario_to_yaml(const Scenario& scenario);

}  // namespace rg
