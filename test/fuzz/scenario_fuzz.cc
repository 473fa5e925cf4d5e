// Fuzz target: the scenario YAML loader with --set overrides (src/scenario/).
//
// Input: a YAML document, optionally followed by a line "#--set" and one "key=value" override per
// line (a YAML comment, so seeds stay loadable scenarios). Properties:
//  - bad input throws ConfigError and nothing else, with a one-line message naming its origin;
//  - an accepted scenario dumps (scenario_to_yaml) to YAML that loads back to the same dump.

#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "fuzz_check.h"
#include "scenario/scenario_loader.h"

namespace rg::fuzz {
namespace {

constexpr std::string_view kSetMarker = "\n#--set\n";

void check_error_message(const std::string& message, const std::vector<std::string>& origins) {
  RG_FUZZ_CHECK(!message.empty(), "a ConfigError says what is wrong");
  RG_FUZZ_CHECK(message.find('\n') == std::string::npos && message.find('\r') == std::string::npos,
                message.c_str());
  bool named = false;
  for (const auto& o : origins) named = named || message.compare(0, o.size(), o) == 0;
  RG_FUZZ_CHECK(named, message.c_str());
}

}  // namespace

int scenario_one_input(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string yaml = input;
  std::vector<std::string> overrides;
  if (const auto at = input.find(kSetMarker); at != std::string::npos) {
    yaml = input.substr(0, at + 1);
    std::string_view rest = std::string_view(input).substr(at + kSetMarker.size());
    while (!rest.empty()) {
      const auto nl = rest.find('\n');
      overrides.emplace_back(rest.substr(0, nl));
      rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    }
  }
  const std::string origin = "fuzz.yaml";
  Scenario s;
  try {
    s = parse_scenario(yaml, origin);
    for (const auto& o : overrides) apply_override(s, o);
    validate_scenario(s, origin);
  } catch (const ConfigError& e) {
    check_error_message(e.what(), {origin, "--set "});
    return 0;
  } catch (const std::exception& e) {
    RG_FUZZ_CHECK(false, (std::string("not a ConfigError: ") + e.what()).c_str());
  }
  // what `reflexgrasp` writes as scenario.yaml must load again, to the same scenario
  const std::string dump = scenario_to_yaml(s);
  std::string again;
  try {
    const Scenario reloaded = parse_scenario(dump, "dump.yaml");
    validate_scenario(reloaded, "dump.yaml");
    again = scenario_to_yaml(reloaded);
  } catch (const std::exception& e) {
    RG_FUZZ_CHECK(false, (std::string("the dump does not load: ") + e.what()).c_str());
  }
  RG_FUZZ_CHECK(again == dump, "dump -> load -> dump changed the scenario");
  return 0;
}

}  // namespace rg::fuzz

RG_FUZZ_TARGET(rg::fuzz::scenario_one_input)
