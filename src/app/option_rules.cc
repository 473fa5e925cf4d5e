// The rules every option of every subcommand obeys, applied once over the whole CLI rather than
// option by option (docs/cli.md "Bad input"): a value given is never empty (an empty --controllers
// is not "the default"), a number is finite, and every number option declares its range, so a
// value outside it is refused before any work starts.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/commands.h"
#include "core/error.h"

namespace rg::app {
namespace {

bool is_number_type(const std::string& type) {
  return type.rfind("FLOAT", 0) == 0 || type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0 ||
         type.rfind("NUMBER", 0) == 0;
}

// CLI11 names a Range "<TYPE> in [lo - hi]"
bool has_range(const CLI::Option* o) {
  return o->get_type_name().find(" in [") != std::string::npos;
}

}  // namespace

void apply_option_rules(CLI::App& app) {
  const CLI::Validator non_empty(
      [](std::string& value) {
        return value.empty() ? std::string(
                                   "an empty value (give a value, or leave the option "
                                   "out for its default)")
                             : std::string();
      },
      "", "NON_EMPTY");
  const CLI::Validator finite(
      [](std::string& value) {
        errno = 0;
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (end == value.c_str()) return std::string();  // not a number: the conversion says so
        if (!std::isfinite(v) || errno == ERANGE) {
          return "'" + printable(value, 40) + "' is not a finite number";
        }
        return std::string();
      },
      "", "FINITE");
  std::string unranged;
  for (CLI::App* sub : app.get_subcommands({})) {
    for (CLI::Option* o : sub->get_options()) {
      if (o->get_type_size() == 0) continue;  // a flag, or --help
      const std::string type = o->get_type_name();
      o->check(non_empty);
      if (!is_number_type(type)) continue;
      if (type.rfind("FLOAT", 0) == 0 || type.rfind("NUMBER", 0) == 0) o->check(finite);
      if (!has_range(o)) unranged += " " + sub->get_name() + " " + o->get_name();
    }
  }
  // a number option without its range is the programmer's omission: every run says so
  RG_CHECK(unranged.empty(), ("number options without a CLI::Range:" + unranged).c_str());
}

}  // namespace rg::app
