#pragma once
// A file's bytes as a string, and a text's line count.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace rg::testing {

// The whole file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A temporary file of an atomic write of `path` (PATH.tmp<pid>, core/atomic_file.h) left beside it.
inline bool temp_file_left(const std::filesystem::path& path) {
  std::error_code ec;
  const std::string stem = path.filename().string() + ".tmp";
  for (const auto& e : std::filesystem::directory_iterator(path.parent_path(), ec)) {
    if (e.path().filename().string().rfind(stem, 0) == 0) return true;
  }
  return false;
}

// The number of '\n' in `s`.
inline int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace rg::testing
