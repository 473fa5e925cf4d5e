#pragma once
// A directory of this process's own under the system's temp directory ($TMPDIR), removed when the
// program ends: two benchmark runs at once (two checkouts' suites on one machine) never write to,
// or remove, each other's outputs.

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace rg::bench {

class PrivateTempDir {
 public:
  explicit PrivateTempDir(const std::string& prefix) {
    std::string name = (std::filesystem::temp_directory_path() / (prefix + "XXXXXX")).string();
    if (::mkdtemp(name.data()) == nullptr) {
      throw std::runtime_error("bench: cannot create a directory like " + name +
                               "; fix: set TMPDIR to a writable directory");
    }
    path_ = name;
  }
  ~PrivateTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  PrivateTempDir(const PrivateTempDir&) = delete;
  PrivateTempDir& operator=(const PrivateTempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace rg::bench
