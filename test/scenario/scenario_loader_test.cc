#include "scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "scenario/scenario_schema.h"
#include "support/scenario_error.h"

namespace rg {
namespace {

using rg::testing::scenario_error_of;

TEST(ScenarioLoader, EmptyDocumentGivesDefaults) {
  const Scenario s = parse_scenario("", "empty.yaml");
  EXPECT_EQ(s.rates.controller_hz, 300.0);
  EXPECT_EQ(s.object.kind, "cup");
}

TEST(ScenarioLoader, ParsesNestedKeys) {
  const Scenario s = parse_scenario(
      "seed: 7\nrates:\n  controller_hz: 1000\nobject:\n  kind: can\n  offset: [0.05, -0.1]\n",
      "x.yaml");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.rates.controller_hz, 1000.0);
  EXPECT_EQ(s.object.kind, "can");
  EXPECT_DOUBLE_EQ(s.object.offset[1], -0.1);
}

TEST(ScenarioLoader, UnknownKeyNamesFileLineAndKey) {
  EXPECT_EQ(
      scenario_error_of("rates:\n  controler_hz: 3\n"),
      "x.yaml:2: rates.controler_hz: unknown key (see `reflexgrasp keys` for the valid ones)");
}

TEST(ScenarioLoader, WrongTypeAndRangeAreErrors) {
  EXPECT_NE(scenario_error_of("rates:\n  controller_hz: fast\n")
                .find("x.yaml:2: rates.controller_hz: "
                      "expected a number"),
            std::string::npos);
  EXPECT_NE(scenario_error_of("model:\n  timestep: 0.5\n").find("out of range"), std::string::npos);
  // any model name is a kind (a file the model's check then looks for: test/app/own_object_test),
  // but not a path or another spelling
  EXPECT_NE(scenario_error_of("object:\n  kind: Cup/x\n").find("'Cup/x' is not a model name"),
            std::string::npos);
  EXPECT_EQ(scenario_error_of("object:\n  kind: mug_2\n"), "");
  EXPECT_NE(scenario_error_of("object:\n  offset: [1]\n").find("expected a list of 2 numbers"),
            std::string::npos);
  EXPECT_NE(scenario_error_of("rates: 3\n").find("expected a map"), std::string::npos);
  EXPECT_NE(scenario_error_of("seed: 1.5\n").find("expected an integer"), std::string::npos);
  EXPECT_NE(scenario_error_of("sensors:\n  tof_noise_std: .nan\n").find("finite"),
            std::string::npos);
}

TEST(ScenarioLoader, MalformedYamlGivesLine) {
  EXPECT_NE(scenario_error_of("rates:\n  controller_hz: [1, 2\n").find("x.yaml:"),
            std::string::npos);
  EXPECT_NE(scenario_error_of("rates:\n  controller_hz: [1, 2\n").find("malformed YAML"),
            std::string::npos);
}

TEST(ScenarioLoader, OverridesAnyKey) {
  Scenario s;
  apply_override(s, "rates.controller_hz=30");
  apply_override(s, "object.offset=[0.06, 0.05]");
  apply_override(s, "object.kind=apple");
  EXPECT_EQ(s.rates.controller_hz, 30.0);
  EXPECT_DOUBLE_EQ(s.object.offset[0], 0.06);
  EXPECT_EQ(s.object.kind, "apple");
  EXPECT_THROW(apply_override(s, "rates.nope=1"), ConfigError);
  EXPECT_THROW(apply_override(s, "rates.controller_hz"), ConfigError);
  EXPECT_THROW(apply_override(s, "rates.controller_hz=-5"), ConfigError);
}

TEST(ScenarioLoader, RateFasterThanPhysicsIsRejected) {
  Scenario s;
  s.rates.controller_hz = 2000;
  EXPECT_THROW(validate_scenario(s, "x.yaml"), ConfigError);
}

TEST(ScenarioLoader, EffectiveScenarioRoundTrips) {
  Scenario s;
  apply_override(s, "rates.controller_hz=1000");
  apply_override(s, "object.offset=[0.06, 0.05]");
  apply_override(s, "seed=42");
  const std::string yaml = scenario_to_yaml(s);
  const Scenario back = parse_scenario(yaml, "effective.yaml");
  EXPECT_EQ(scenario_to_yaml(back), yaml);
  EXPECT_EQ(back.seed, 42u);
  EXPECT_EQ(back.rates.controller_hz, 1000.0);
}

TEST(ScenarioLoader, MissingFileIsAClearError) {
  try {
    load_scenario("/nonexistent/s.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/s.yaml: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace rg
