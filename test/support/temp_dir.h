#pragma once
// Paths unique to the running test and to this process: ctest runs tests in parallel
// processes, and two checkouts (two CI jobs, a build beside a test run) may run the suite at once
// in one temp dir, so no two tests and no two runs share a file or a directory.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace rg::testing {

namespace detail {
inline const std::string*& test_root_path() {
  static const std::string* path = nullptr;  // never destroyed: the exit handler reads it
  return path;
}
inline void remove_test_root() {
  std::error_code ec;
  std::filesystem::remove_all(*test_root_path(), ec);
}
}  // namespace detail

// "<::testing::TempDir()>/reflexgrasp-XXXXXX" ($TEST_TMPDIR under ctest), made once per process
// and removed with everything in it when the process exits.
inline const std::string& test_root() {
  const std::string*& path = detail::test_root_path();
  if (!path) {
    std::string pattern = ::testing::TempDir();
    if (!pattern.empty() && pattern.back() != '/') pattern += '/';
    pattern += "reflexgrasp-XXXXXX";
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp " + pattern + " failed");
    path = new std::string(pattern);
    std::atexit(detail::remove_test_root);
  }
  return *path;
}

// "<test root>/<suite>_<test><suffix>"; a parameterized test's '/' ("Cases/BadInput.Refused/3")
// becomes '_', so the name stays one file name
inline std::string test_temp_path(const std::string& suffix) {
  std::string name =
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) +
      "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
  for (char& c : name) c = c == '/' ? '_' : c;
  return test_root() + "/" + name + suffix;
}

// "<test root>/<suite>_<test>_<name>" with nothing there (what an earlier run left is removed):
// the code under test creates it.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(test_temp_path("_" + name)).lexically_normal();
  std::filesystem::remove_all(dir);
  return dir;
}

// The same directory, created empty.
inline std::filesystem::path empty_dir(const std::string& name) {
  const std::filesystem::path dir = fresh_dir(name);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace rg::testing
