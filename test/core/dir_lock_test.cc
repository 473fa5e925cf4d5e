// One writer per results directory (core/dir_lock.h): a second process is refused at once with
// the holder's pid, the holder may lock again, and the lock dies with its process.

#include "core/dir_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

// A child process that locks `dir`, says so through a pipe, and holds it until told to exit.
struct Holder {
  pid_t pid = -1;
  int to_child = -1;
  explicit Holder(const std::string& dir) {
    int up[2], down[2];
    EXPECT_EQ(::pipe(up), 0);
    EXPECT_EQ(::pipe(down), 0);
    pid = ::fork();
    if (pid == 0) {
      char ok = 'n';
      try {
        lock_results_dir(dir, "--out");
        ok = 'y';
      } catch (...) {
      }
      (void)!::write(up[1], &ok, 1);
      char c;
      (void)!::read(down[0], &c, 1);
      ::_exit(0);
    }
    char ok = 0;
    EXPECT_EQ(::read(up[0], &ok, 1), 1);
    EXPECT_EQ(ok, 'y');
    to_child = down[1];
    ::close(up[0]);
    ::close(up[1]);
    ::close(down[0]);
  }
  void exit() {
    (void)!::write(to_child, "x", 1);
    ::close(to_child);
    int status = 0;
    ::waitpid(pid, &status, 0);
  }
};

std::string error_of(const std::string& dir) {
  try {
    lock_results_dir(dir, "--out");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DirLock, ASecondProcessIsRefusedNamingTheHolderUntilItExits) {
  const std::filesystem::path dir = testing::empty_dir("study");
  Holder holder(dir.string());
  const std::string error = error_of(dir.string());
  EXPECT_NE(error.find("--out " + dir.string()), std::string::npos) << error;
  EXPECT_NE(error.find("process " + std::to_string(holder.pid)), std::string::npos) << error;
  EXPECT_NE(error.find("is writing to this directory"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  // nothing was added to the directory
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  holder.exit();
  // the kernel dropped the lock with the process: no stale lock to delete
  EXPECT_EQ(error_of(dir.string()), "");
  // and this process may take it again (a sweep and its variants)
  EXPECT_EQ(error_of(dir.string()), "");
}

TEST(DirLock, AMissingDirectoryIsAnIoErrorNamingIt) {
  const std::filesystem::path dir = testing::fresh_dir("missing");
  try {
    lock_results_dir(dir.string(), "--out");
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rg
