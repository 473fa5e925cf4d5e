// Each parameter is registered once (scenario_schema.cc) and from that one entry reaches the
// loader, the --set overrides, the effective-scenario dump, `reflexgrasp keys` and the controller.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/error.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_schema.h"
#include "support/cli_runner.h"
#include "support/scenario_error.h"
#include "trial/controller_factory.h"

namespace rg {
namespace {

using rg::testing::scenario_error_of;

std::string value_text(const Scenario& s, const ScenarioKey& key) {
  YAML::Emitter e;
  key.emit(s, e);
  return e.c_str();
}

std::string section_of(const std::string& name) { return name.substr(0, name.find('.')); }
std::string leaf_of(const std::string& name) { return name.substr(name.find('.') + 1); }

// `name: value` as a scenario file writes it
std::string yaml_of(const std::string& name, const std::string& value) {
  if (name.find('.') == std::string::npos) return name + ": " + value + "\n";
  return section_of(name) + ":\n  " + leaf_of(name) + ": " + value + "\n";
}

// A value of `key` inside its range and different from the default's (number keys only).
double other_value(const ScenarioKey& key, double current) {
  const double v = current != 0.0 ? current * 0.9 : key.min + 0.25 * (key.max - key.min);
  return std::clamp(v, key.min, key.max);
}

TEST(ScenarioRegistry, EveryKeyIsRegisteredOnce) {
  std::set<std::string> names;
  for (const auto& k : scenario_keys()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    EXPECT_FALSE(k.doc.empty()) << k.name;
    if (!k.unit.empty()) {
      EXPECT_NE(k.doc.find("[" + k.unit + "]"), std::string::npos) << k.name;
    }
  }
}

TEST(ScenarioRegistry, EveryKeyReachesTheLoaderTheOverridesAndTheDump) {
  const Scenario defaults;
  const std::string default_dump = scenario_to_yaml(defaults);
  const YAML::Node dump = YAML::Load(default_dump);
  for (const auto& k : scenario_keys()) {
    const std::string text = value_text(defaults, k);
    // the dump holds it under its section
    const YAML::Node node = k.name.find('.') == std::string::npos
                                ? dump[k.name]
                                : dump[section_of(k.name)][leaf_of(k.name)];
    EXPECT_TRUE(node.IsDefined()) << k.name;

    // a file and an override of the default value change nothing
    EXPECT_EQ(scenario_to_yaml(parse_scenario(yaml_of(k.name, text), "x.yaml")), default_dump)
        << k.name;
    Scenario overridden;
    apply_override(overridden, k.name + "=" + text);
    EXPECT_EQ(scenario_to_yaml(overridden), default_dump) << k.name;

    // another value changes this key's field and no other key's
    if (std::isnan(k.min)) continue;
    const double v = other_value(k, std::stod(text));
    Scenario changed;
    std::ostringstream assignment;
    assignment.precision(17);
    assignment << k.name << "=" << v;
    apply_override(changed, assignment.str());
    for (const auto& other : scenario_keys()) {
      if (other.name == k.name) {
        EXPECT_NE(value_text(changed, other), text) << k.name;
      } else {
        EXPECT_EQ(value_text(changed, other), value_text(defaults, other))
            << k.name << " changed " << other.name;
      }
    }
  }
}

TEST(ScenarioRegistry, EveryKeyIsInTheKeysListing) {
  const rg::testing::CliResult r = rg::testing::run_cli("keys");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& k : scenario_keys()) {
    EXPECT_NE(r.out.find(k.name + " "), std::string::npos) << k.name;
    EXPECT_NE(r.out.find(k.doc), std::string::npos) << k.name;
  }
}

TEST(ScenarioRegistry, DegreeKeysHoldRadiansAndDumpTheDegreesWritten) {
  Scenario s =
      parse_scenario("reflex:\n  theta_close_deg: 33.3\ngrasp:\n  power_wrap_deg: 45\n", "x.yaml");
  EXPECT_EQ(s.reflex.theta_close, 33.3 * kDeg);
  EXPECT_EQ(s.regrasp.power_wrap, 45 * kDeg);
  // the dump writes the degrees given (as every double, to 17 digits), not the radians
  const std::string dump = scenario_to_yaml(s);
  EXPECT_EQ(YAML::Load(dump)["reflex"]["theta_close_deg"].as<double>(), 33.3) << dump;
  EXPECT_NE(dump.find("power_wrap_deg: 45\n"), std::string::npos);
  EXPECT_NE(scenario_to_yaml(Scenario{}).find("theta_close_deg: 80\n"), std::string::npos);
  EXPECT_EQ(parse_scenario(dump, "dump.yaml").reflex.theta_close, s.reflex.theta_close);
}

// The example: one default, and a key set in a scenario is the controller's value.
TEST(ScenarioRegistry, TheControllerRunsTheScenarioDefaultsAndOverrides) {
  const GraspControllerConfig built = make_controller_config(Scenario{}, ControllerKind::kFull);
  const GraspControllerConfig plain;
  EXPECT_EQ(built.task.grasp_depth, plain.task.grasp_depth);
  EXPECT_EQ(built.task.approach_distance, plain.task.approach_distance);
  EXPECT_EQ(built.task.transport.v_max, plain.task.transport.v_max);
  EXPECT_EQ(built.compliance.kp_scale, plain.compliance.kp_scale);
  EXPECT_EQ(built.reflex.theta_close, plain.reflex.theta_close);
  EXPECT_EQ(built.arm.kp, plain.arm.kp);
  EXPECT_EQ(built.finger.kp_flex, plain.finger.kp_flex);
  EXPECT_EQ(built.regrasp_geometry.power_wrap, plain.regrasp_geometry.power_wrap);

  Scenario s;
  for (const char* o : {"reflex.field_kp_scale=0.1", "reflex.theta_close_deg=70", "task.speed=0.4",
                        "task.grasp_depth=0.11", "grasp.pull_depth=0.05", "arm.kp=[1,2,3,4,5,6,7]",
                        "finger.kd=0.07", "reflex.d_near=0.04"}) {
    apply_override(s, o);
  }
  const GraspControllerConfig c = make_controller_config(s, ControllerKind::kFull);
  EXPECT_EQ(c.compliance.kp_scale, 0.1);
  EXPECT_EQ(c.reflex.theta_close, 70 * kDeg);
  EXPECT_EQ(c.task.transport.v_max, 0.4);
  EXPECT_EQ(c.task.grasp_depth, 0.11);
  EXPECT_EQ(c.regrasp_geometry.pull_depth, 0.05);
  EXPECT_EQ(c.arm.kp[6], 7.0);
  EXPECT_EQ(c.finger.kd, 0.07);
  EXPECT_EQ(c.reflex.d_near, 0.04);
}

TEST(ScenarioRegistry, ListKeysAreTypedAndCheckedAtLoad) {
  const Scenario s = parse_scenario(
      "grid:\n  controllers: full, baseline\nclutter:\n  kinds: [cup, can]\n"
      "  top_down_classes: bowl , coffee\n",
      "x.yaml");
  EXPECT_EQ(s.grid.controllers, (std::vector<std::string>{"full", "baseline"}));
  EXPECT_EQ(s.clutter.kinds, (std::vector<std::string>{"cup", "can"}));
  EXPECT_EQ(s.clutter.top_down_classes, (std::vector<std::string>{"bowl", "coffee"}));
  EXPECT_NE(scenario_to_yaml(s).find("top_down_classes: bowl,coffee\n"), std::string::npos);

  EXPECT_EQ(scenario_error_of("clutter:\n  top_down_classes: bowl,plate\n"),
            "x.yaml:2: clutter.top_down_classes: unknown entry 'plate' (expected "
            "cup|apple|can|bowl|coffee)");
  EXPECT_EQ(scenario_error_of("grid:\n  controllers: baseline,,full\n"),
            "x.yaml:2: grid.controllers: entry 2 is empty; fix: remove the extra comma (e.g. a,b)");
  EXPECT_NE(scenario_error_of("grid:\n  controllers: fully\n").find("unknown entry 'fully'"),
            std::string::npos);
  EXPECT_NE(scenario_error_of("clutter:\n  kinds: [cup, [can]]\n").find("x.yaml:2: clutter.kinds:"),
            std::string::npos);
  Scenario o;
  EXPECT_THROW(apply_override(o, "clutter.kinds=cup,banana"), ConfigError);
}

}  // namespace
}  // namespace rg

namespace rg {
namespace {

// Issue 31 (K): every interval is checked ordered by one rule, keyed on its doc ("[min, max]
// ..."); a key named like an interval without that doc would escape it, so none may exist.
TEST(ScenarioRegistry, EveryIntervalKeySaysSoAndIsRefusedReversed) {
  int intervals = 0;
  for (const ScenarioKey& k : scenario_keys()) {
    const std::string leaf = k.name.substr(k.name.rfind('.') + 1);
    const bool named = leaf.size() > 6 && leaf.compare(leaf.size() - 6, 6, "_range") == 0;
    const bool region = leaf.rfind("region_", 0) == 0;
    YAML::Emitter value;
    k.emit(Scenario{}, value);
    const YAML::Node pair = YAML::Load(value.c_str());
    // a pair of numbers so named (sensors.tof_max_range is one number, a distance)
    if ((!named && !region) || !pair.IsSequence() || pair.size() != 2) continue;
    ++intervals;
    EXPECT_EQ(k.doc.rfind("[min, max]", 0), 0u) << k.name << ": " << k.doc;
    Scenario s;
    std::string error;
    try {
      apply_override(s, k.name + "=[0.2, 0.1]");
    } catch (const ConfigError& e) {
      error = e.what();
    }
    EXPECT_NE(error.find("[0.2, 0.1] is reversed (min above max); fix: [0.1, 0.2]"),
              std::string::npos)
        << k.name << ": " << error;
  }
  EXPECT_GE(intervals, 4);  // grid.x_range, grid.y_range, clutter.region_x, clutter.region_y
}

// Issue 31 (H): a document is one map whose keys are given once in any spelling, with no control
// character in any string.
TEST(ScenarioLoader, OneDocumentOneSpellingNoControlCharacters) {
  const auto error = [](const std::string& yaml) { return scenario_error_of(yaml); };
  EXPECT_NE(error("seed: 1\n---\nseed: 2\n").find("x.yaml:3: a second YAML document"),
            std::string::npos);
  EXPECT_NE(error("object: {mass: 0.12}\nobject.mass: 0.3\n")
                .find("x.yaml:2: object.mass: given twice (also at x.yaml:1)"),
            std::string::npos);
  EXPECT_NE(error("model:\n  scene: \"a\\0b.xml\"\n").find("model.scene: a control character"),
            std::string::npos);
  EXPECT_NE(error("object:\n  mass:\nseed: 3\n")
                .find("x.yaml:2: object.mass: expected a number, "
                      "got no value"),
            std::string::npos);
  // yaml-cpp 0.7 does not advance past a line that starts with a flow character and hands out
  // empty documents there for ever: refused at once, not a hang (fuzz input) nor an empty scenario
  EXPECT_NE(error(",eed: 1\nmodel:\n  timestep:: 1 0.001\nseed: 2")
                .find("x.yaml:1: malformed YAML: the parser cannot read on from here"),
            std::string::npos);
  EXPECT_NE(error("]").find("x.yaml:1: malformed YAML"), std::string::npos);
  // an empty second document is still a second document; comments alone are no document
  EXPECT_NE(error("seed: 1\n---\n").find("a second YAML document"), std::string::npos);
  EXPECT_EQ(error("# nothing here\n"), "");
  // the same key once in each of two sections is two keys
  EXPECT_EQ(error("object: {mass: 0.2}\ngrid: {step: 0.05}\n"), "");
}

}  // namespace
}  // namespace rg
