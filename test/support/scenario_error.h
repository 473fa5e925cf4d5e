#pragma once
// The message a scenario's YAML is refused with.

#include <string>

#include "core/error.h"
#include "scenario/scenario_loader.h"

namespace rg::testing {

// The ConfigError's message parsing `yaml` (as "x.yaml") throws; "" when it loads.
inline std::string scenario_error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "x.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace rg::testing
