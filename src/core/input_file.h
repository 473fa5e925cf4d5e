#pragma once
// Reads a file a user named (--scenario, model.scene, --model): only a regular file (after
// symlinks) of at most kMaxInputBytes is read, so /dev/zero, a FIFO or a directory is a
// ConfigError naming `what`, never an endless read or defaults read from nothing.

#include <cstddef>
#include <string>

namespace rg {

inline constexpr std::size_t kMaxInputBytes = 16u << 20;  // 16 MiB (docs/cli.md "Bad input")

// Throws ConfigError "what path: reason; fix: ..." for a missing, non-regular, oversized or
// (unless allow_empty) empty file.
std::string read_input_file(const std::string& path, const std::string& what,
                            bool allow_empty = false);

}  // namespace rg
