#include "scenario/scenario_loader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"
#include "scenario/scenario_schema.h"

namespace rg {
namespace {

// yaml-cpp's words for what went wrong, made specific where they are not
std::string yaml_problem(const std::string& msg) {
  // its depth guard (a document nested thousands deep) says only "bad file"
  if (msg.find("exceeded maximum") != std::string::npos || msg == "bad file") {
    return "nested too deeply (lists or maps inside each other); fix: a scenario is a map of keys "
           "whose values are numbers, names or short lists";
  }
  return printable(msg, 200);
}

std::string where(const std::string& origin, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return origin;
  return origin + ":" + std::to_string(m.line + 1);
}

// Where each of the first two documents of a text starts, and whether it holds anything.
class DocumentStarts final : public YAML::EventHandler {
 public:
  struct Document {
    YAML::Mark start;
    YAML::Mark first;  // of its first node, when it has one
    bool content = false;
  };
  std::vector<Document> documents;

  void OnDocumentStart(const YAML::Mark& m) override { documents.push_back({m, m, false}); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { seen(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    seen(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    seen(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    seen(m);
  }
  void OnMapEnd() override {}

 private:
  void seen(const YAML::Mark& m) {
    if (documents.empty() || documents.back().content) return;
    documents.back().first = m;
    documents.back().content = true;
  }
};

// The one YAML document of `text` (a null node when it is empty). yaml-cpp 0.7 (Debian 12)
// does not advance on some malformed input (a leading ',') and hands out empty documents at the
// same place for ever: LoadAll would never return, and Load would read the text as empty. So the
// documents are counted here, two at most, and a document that starts where the one before it
// did is malformed text. `what` names the file in messages (empty for a --set value).
YAML::Node one_document(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  while (starts.documents.size() < 2 && parser.HandleNextDocument(starts)) {
  }
  const auto& docs = starts.documents;
  // "FILE:LINE: ", or nothing for a --set value (one line: its caller names the key)
  const auto at = [&](const YAML::Mark& m) {
    return what.empty() ? std::string() : what + ":" + std::to_string(m.line + 1) + ": ";
  };
  if (docs.size() == 2 && docs[1].start.pos == docs[0].start.pos) {
    throw ConfigError(at(docs[0].start) +
                      "malformed YAML: the parser cannot read on from here; fix: remove the flow "
                      "character (',', ']' or '}') that starts it, or quote the value");
  }
  if (docs.size() == 2) {
    throw ConfigError(at(docs[1].first) +
                      "a second YAML document (after '---'); fix: one document (merge them, or "
                      "remove the '---')");
  }
  if (docs.empty() || !docs[0].content) return YAML::Node();
  return YAML::Load(text);
}

// The first control character of any scalar in `node` (a NUL would cut a path short, a line
// break split a message), or npos; `at` is set to the scalar holding it.
std::size_t control_char(const YAML::Node& node, YAML::Node* at) {
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    for (std::size_t i = 0; i < text.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(text[i]);
      if (c < 0x20 || c == 0x7f) {
        *at = node;
        return i;
      }
    }
    return std::string::npos;
  }
  if (node.IsSequence()) {
    for (const auto& item : node) {
      if (const std::size_t i = control_char(item, at); i != std::string::npos) return i;
    }
  }
  return std::string::npos;
}

// Every key given in a document, by its full dotted name, with the line it was given on: the
// same key in any spelling (nested `object: {mass: ..}` and dotted `object.mass:`) is refused.
using SeenKeys = std::map<std::string, std::string>;

// Walks a YAML map; every leaf must be a registered key, every inner map a section.
void apply_map(Scenario& s, const YAML::Node& map, const std::string& prefix,
               const std::string& origin, SeenKeys& seen) {
  for (const auto& item : map) {
    if (!item.first.IsScalar()) {
      throw ConfigError(where(origin, item.first) + ": " + prefix +
                        "<key>: a key must be a plain name, not a list or map (see `reflexgrasp "
                        "keys`)");
    }
    const std::string name = prefix + item.first.Scalar();
    const std::string here = where(origin, item.first);
    if (const auto [at, fresh] = seen.emplace(name, here); !fresh) {
      throw ConfigError(here + ": " + printable(name) + ": given twice (also at " + at->second +
                        "); fix: keep one of them");
    }

    const YAML::Node& value = item.second;
    if (const ScenarioKey* key = find_scenario_key(name)) {
      // a value with no mark of its own (`key:` and nothing) is reported on its key's line
      const std::string value_at = value.IsNull() ? here : where(origin, value);
      YAML::Node bad;
      if (const std::size_t i = control_char(value, &bad); i != std::string::npos) {
        throw ConfigError(where(origin, bad) + ": " + name + ": a control character (" +
                          printable(bad.Scalar().substr(i, 1)) + ") in '" +
                          printable(bad.Scalar()) + "'; fix: remove it");
      }
      try {
        key->set(s, value);
        if (name == "model.scene") s.model.scene_origin = value_at;
      } catch (const ConfigError& e) {
        throw ConfigError(value_at + ": " + name + ": " + e.what());
      } catch (const YAML::Exception& e) {
        throw ConfigError(value_at + ": " + name + ": " + printable(e.msg, 200));
      }
    } else if (is_scenario_section(name)) {
      if (!value.IsMap()) {
        throw ConfigError(where(origin, value) + ": " + name +
                          ": expected a map of keys (see `reflexgrasp keys`)");
      }
      apply_map(s, value, name + ".", origin, seen);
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
    root = one_document(yaml_text, origin);
  } catch (const YAML::Exception& e) {
    const std::string line = e.mark.is_null() ? "" : ":" + std::to_string(e.mark.line + 1);
    throw ConfigError(origin + line + ": malformed YAML: " + yaml_problem(e.msg));
  }
  Scenario s;
  if (root.IsNull()) return s;
  if (!root.IsMap()) throw ConfigError(origin + ": expected a YAML map of scenario keys");
  SeenKeys seen;
  apply_map(s, root, "", origin, seen);
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  // an empty file is the defaults, as an empty YAML document is
  Scenario s = parse_scenario(read_input_file(path, "--scenario", true), path);
  // one --set per key: with two, which one the user meant is a guess
  std::set<std::string> set_keys;
  for (const auto& o : overrides) {
    const std::string name = o.substr(0, o.find('='));
    if (!set_keys.insert(name).second) {
      throw ConfigError("--set " + printable(name) + ": given twice; fix: keep one of them");
    }
  }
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
    const std::string text = assignment.substr(eq + 1);
    const YAML::Node value = one_document(text, "");
    YAML::Node bad;
    if (const std::size_t i = control_char(value, &bad); i != std::string::npos) {
      throw ConfigError("a control character (" + printable(bad.Scalar().substr(i, 1)) +
                        ") in the value; fix: remove it");
    }
    key->set(s, value);
    if (name == "model.scene") s.model.scene_origin = "--set";
  } catch (const ConfigError& e) {
    throw ConfigError("--set " + name + ": " + e.what());
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + name + ": malformed value: " + yaml_problem(e.msg));
  }
}

void validate_scenario(const Scenario& s, const std::string& origin) {
  const double physics_hz = 1.0 / s.model.timestep;
  auto rate_ok = [&](double hz, const char* key) {
    if (hz > physics_hz * (1 + 1e-9)) {
      throw ConfigError(origin + ": " + key + ": " + short_number(hz) +
                        " Hz is faster than the physics step (" + short_number(physics_hz) +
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

void check_loadable(const Scenario& s, const std::string& origin) {
  try {
    (void)parse_scenario(scenario_to_yaml(s), "");
  } catch (const ConfigError& e) {
    // ":LINE: " of the generated text means nothing to the user: the key does
    std::string what = e.what();
    const std::size_t colon = what.find(": ");
    if (what.rfind(':', 0) == 0 && colon != std::string::npos) what = what.substr(colon + 2);
    throw ConfigError(origin + ": makes " + what + "; fix: a value that keeps the key in range");
  }
  validate_scenario(s, origin);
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
