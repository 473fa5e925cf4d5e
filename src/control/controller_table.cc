#include "control/controller_table.h"

#include <algorithm>
#include <deque>

#include "core/error.h"

namespace rg {
namespace {

std::vector<ControllerSpec>& table() {
  static std::vector<ControllerSpec> rows(kPaperControllers.begin(), kPaperControllers.end());
  return rows;
}

}  // namespace

const std::vector<ControllerSpec>& controller_table() { return table(); }

ControllerKind add_controller(ControllerSpec spec) {
  const std::string name = spec.name ? spec.name : "";
  const bool shape =
      !name.empty() && name.size() <= 32 && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
      });
  if (!shape) {
    throw ConfigError("add_controller: '" + name +
                      "' is not a controller name; fix: 1-32 of [a-z0-9_]");
  }
  if (find_controller(name)) {
    throw ConfigError("add_controller: '" + name + "' is already a controller; fix: a new name");
  }
  // the names outlive the row's copies (a deque never moves what it holds)
  static std::deque<std::string> names;
  names.push_back(name);
  spec.name = names.back().c_str();
  spec.kind = static_cast<ControllerKind>(table().size());
  table().push_back(spec);
  return spec.kind;
}

const ControllerSpec& controller_spec(ControllerKind kind) {
  for (const ControllerSpec& c : table()) {
    if (c.kind == kind) return c;
  }
  return table().back();  // unreachable: every kind has its row (a test checks it)
}

const ControllerSpec* find_controller(const std::string& name) {
  for (const ControllerSpec& c : table()) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const ControllerSpec& c : table()) names.emplace_back(c.name);
  return names;
}

int controller_rank(const std::string& name) {
  for (std::size_t i = 0; i < table().size(); ++i) {
    if (name == table()[i].name) return static_cast<int>(i);
  }
  return static_cast<int>(table().size());
}

const char* to_string(ControllerKind kind) { return controller_spec(kind).name; }

ControllerKind controller_kind(const std::string& name) {
  if (const ControllerSpec* c = find_controller(name)) return c->kind;
  std::string expected;
  for (const ControllerSpec& c : table()) {
    expected += (expected.empty() ? "" : "|") + std::string(c.name);
  }
  throw ConfigError("controller '" + name + "': unknown (expected " + expected + ")");
}

ReflexSwitches reflexes_of(ControllerKind kind) { return controller_spec(kind).reflexes; }

}  // namespace rg
