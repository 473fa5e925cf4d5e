#include "sim/data_paths.h"

#include <cstdlib>
#include <filesystem>

#include "core/error.h"

namespace rg {

std::string data_root() {
  if (const char* env = std::getenv("RG_DATA_DIR"); env && *env) return env;
  return RG_SOURCE_DIR;
}

std::string resolve_data_path(const std::string& path, const std::string& key) {
  namespace fs = std::filesystem;
  if (fs::exists(path)) return fs::absolute(path).lexically_normal().string();
  const fs::path under_root = fs::path(data_root()) / path;
  if (!fs::path(path).is_absolute() && fs::exists(under_root)) {
    return under_root.lexically_normal().string();
  }
  throw ConfigError(key + ": file not found: '" + path + "' (give a path relative to the repo " +
                    "root " + data_root() +
                    " or an absolute one; set RG_DATA_DIR to move the root)");
}

}  // namespace rg
