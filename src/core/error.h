#pragma once
// Errors at load/configure time (docs/design.md, "Errors") and the CHECK for internal invariants.

#include <stdexcept>
#include <string>
#include <string_view>

namespace rg {

// A bad input a user can fix: the message names the file/key and the fix. The CLI prints it as
// one line and exits with code 2.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
};

// A file system failure while writing results (disk full, a file made unwritable, a rename that
// failed): the user's machine, not a bug. The CLI prints it as one line and exits with code 1.
class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& what) : std::runtime_error(what) {}
};

[[noreturn]] void check_failed(const char* expr, const char* file, int line, const char* msg);

// User text quoted in a ConfigError: control characters escaped (\n, \x01) and cut after
// `max_chars`, so that a multi-line YAML scalar still makes a one-line message.
std::string printable(std::string_view text, std::size_t max_chars = 80);

// A number as a message prints it: at most 6 significant digits ("%.6g": 1e+308, not 309 digits).
std::string short_number(double value);

}  // namespace rg

#define RG_CHECK(cond, msg) ((cond) ? (void)0 : ::rg::check_failed(#cond, __FILE__, __LINE__, msg))
