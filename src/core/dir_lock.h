#pragma once
// One writer per results directory: an advisory lock (flock) on the directory itself, taken
// before the first byte is written into it. The lock adds no file (a refused run leaves the
// directory byte-identical) and dies with the process (the kernel drops it when the descriptor
// closes, on any exit or kill), so no stale lock ever needs deleting.

#include <string>

namespace rg {

// Locks the existing directory `dir` for this process until it exits. Locking a directory this
// process already holds is a no-op (a sweep and its variants). Throws ConfigError naming `flag`,
// `dir` and the other process (pid and command line, from /proc/locks) when another process holds
// it, and IoError when the directory cannot be opened.
void lock_results_dir(const std::string& dir, const std::string& flag);

}  // namespace rg
