#pragma once
// Checks an output path a command was given (--out, --frames) before anything is written, so a
// path that cannot work is a ConfigError naming the flag, never a filesystem exception later.

#include <string>

namespace rg {

// An output directory: not empty, not an existing non-directory, no symlink loop, and its
// nearest existing ancestor a writable directory outside /proc and /sys. Creates nothing.
void check_output_dir(const std::string& path, const std::string& flag);

// An output file: not empty, not an existing directory, its parent an existing or creatable
// directory (as check_output_dir). Creates nothing.
void check_output_file(const std::string& path, const std::string& flag);

}  // namespace rg
