#include "control/controller_table.h"

#include "core/error.h"

namespace rg {

const ControllerSpec& controller_spec(ControllerKind kind) {
  for (const ControllerSpec& c : kControllerTable) {
    if (c.kind == kind) return c;
  }
  return kControllerTable.back();  // unreachable: every kind has its row (a test checks it)
}

const ControllerSpec* find_controller(const std::string& name) {
  for (const ControllerSpec& c : kControllerTable) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const ControllerSpec& c : kControllerTable) names.emplace_back(c.name);
  return names;
}

int controller_rank(const std::string& name) {
  for (std::size_t i = 0; i < kControllerTable.size(); ++i) {
    if (name == kControllerTable[i].name) return static_cast<int>(i);
  }
  return static_cast<int>(kControllerTable.size());
}

const char* to_string(ControllerKind kind) { return controller_spec(kind).name; }

ControllerKind controller_kind(const std::string& name) {
  if (const ControllerSpec* c = find_controller(name)) return c->kind;
  std::string expected;
  for (const ControllerSpec& c : kControllerTable) {
    expected += (expected.empty() ? "" : "|") + std::string(c.name);
  }
  throw ConfigError("controller '" + name + "': unknown (expected " + expected + ")");
}

ReflexSwitches reflexes_of(ControllerKind kind) { return controller_spec(kind).reflexes; }

}  // namespace rg
