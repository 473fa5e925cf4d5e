#pragma once
// Paths in the test temp dir (::testing::TempDir(), $TEST_TMPDIR under ctest) unique to the
// running test: ctest runs tests in parallel processes, so no two tests share a file or a
// directory.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace rg::testing {

// "<temp dir>/<suite>_<test><suffix>"; a parameterized test's '/' ("Cases/BadInput.Refused/3")
// becomes '_', so the name stays one file name
inline std::string test_temp_path(const std::string& suffix) {
  std::string name =
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) +
      "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
  for (char& c : name) c = c == '/' ? '_' : c;
  return ::testing::TempDir() + "/" + name + suffix;
}

// "<temp dir>/<suite>_<test>_<name>" with nothing there (what an earlier run left is removed):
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
