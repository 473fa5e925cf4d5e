#pragma once
// Where models/ and scenarios/ live: paths in scenarios are relative to the repo root (or the
// current directory), so a run works from any directory of a source checkout.

#include <string>

namespace rg {

// The repo root: $RG_DATA_DIR if set, else the source tree this binary was built from.
std::string data_root();
// `path` itself if it exists (absolute or relative to the current directory), else
// data_root()/path if that exists; otherwise throws ConfigError naming `key` and the fix.
std::string resolve_data_path(const std::string& path, const std::string& key);

}  // namespace rg
