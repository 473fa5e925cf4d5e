#pragma once
// The one parser of list-valued input: scenario list keys (grid.controllers, clutter.kinds,
// clutter.top_down_classes) and the CLI's list flags (--controllers, --params). Entries are
// separated by commas, the spaces around each are trimmed; an empty entry, an entry given twice or
// (when `allowed` is not empty) one outside `allowed` is a ConfigError naming the entry.

#include <string>
#include <vector>

namespace rg {

// "a, b,c" -> {a, b, c}; "" (or only spaces) is the empty list.
std::vector<std::string> parse_list(const std::string& text,
                                    const std::vector<std::string>& allowed = {});
// Checks entries that arrive one by one (a YAML sequence) as parse_list checks its entries.
void check_list(const std::vector<std::string>& entries, const std::vector<std::string>& allowed);
// a|b|c, the allowed values as errors and docs show them
std::string alternatives_text(const std::vector<std::string>& allowed);
// {a, b} -> "a,b": how a list key is written back (scenario_to_yaml)
std::string join_list(const std::vector<std::string>& entries);

}  // namespace rg
