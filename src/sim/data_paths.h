#pragma once
// Where models/ and scenarios/ live, so a run works from any directory of a source checkout.
// Model files resolve by their own rule (sim/model_files.h: data root only, never the current
// directory).

#include <string>

namespace rg {

// The repo root: $RG_DATA_DIR if set, else the source tree this binary was built from.
std::string data_root();
// A scenario file (the benches): `path` itself if it exists (absolute or relative to the current
// directory), else data_root()/path if that exists; otherwise throws ConfigError naming `key`.
std::string resolve_data_path(const std::string& path, const std::string& key);

}  // namespace rg
