#include "scenario/list_value.h"

#include <algorithm>

#include "core/error.h"

namespace rg {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

std::string alternatives_text(const std::vector<std::string>& allowed) {
  std::string text;
  for (const auto& a : allowed) {
    if (!text.empty()) text += '|';
    text += a;
  }
  return text;
}

std::string join_list(const std::vector<std::string>& entries) {
  std::string text;
  for (const auto& e : entries) {
    if (!text.empty()) text += ',';
    text += e;
  }
  return text;
}

void check_list(const std::vector<std::string>& entries, const std::vector<std::string>& allowed) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string& e = entries[i];
    if (e.empty()) {
      throw ConfigError("entry " + std::to_string(i + 1) +
                        " is empty; fix: remove the extra comma (e.g. a,b)");
    }
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), e) == allowed.end()) {
      throw ConfigError("unknown entry '" + printable(e) + "' (expected " +
                        alternatives_text(allowed) + ")");
    }
    if (std::find(entries.begin(), entries.begin() + static_cast<std::ptrdiff_t>(i), e) !=
        entries.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw ConfigError("entry '" + printable(e) + "' is listed twice; fix: list it once");
    }
  }
}

std::vector<std::string> parse_list(const std::string& text,
                                    const std::vector<std::string>& allowed) {
  std::vector<std::string> entries;
  if (trimmed(text).empty()) return entries;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    entries.push_back(trimmed(text.substr(begin, comma - begin)));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  check_list(entries, allowed);
  return entries;
}

}  // namespace rg
