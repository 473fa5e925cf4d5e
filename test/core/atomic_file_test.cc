#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "support/file_text.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

using rg::testing::empty_dir;
using rg::testing::slurp;

// the message of the runtime_error that `write` throws ("" when it throws none)
template <typename F>
std::string error_of(F write) {
  try {
    write();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, WritesTheContentAndLeavesNoTemporaryFile) {
  const fs::path dir = empty_dir("write");
  const std::string path = (dir / "a.txt").string();
  write_file_atomically(path, "first\n");
  EXPECT_EQ(slurp(path), "first\n");
  write_file_atomically(path, std::string("second\0bytes", 12));
  EXPECT_EQ(slurp(path), std::string("second\0bytes", 12));
  EXPECT_FALSE(rg::testing::temp_file_left(path));
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingDirectoryNamesTheFileAndTheFix) {
  const fs::path dir = empty_dir("missing");
  const std::string path = (dir / "no_such_dir" / "a.txt").string();
  const std::string error = error_of([&] { write_file_atomically(path, "x"); });
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  EXPECT_NE(error.find("does not exist; create it"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir / "no_such_dir"));
  fs::remove_all(dir);
}

TEST(AtomicFile, FailedRenameKeepsTheTargetAndRemovesTheTemporaryFile) {
  const fs::path dir = empty_dir("rename");
  // a non-empty directory where the file should go: the rename fails
  const fs::path target = dir / "taken";
  fs::create_directories(target / "inside");
  const std::string error = error_of([&] { write_file_atomically(target.string(), "x"); });
  EXPECT_EQ(error.rfind(target.string() + ": rename from ", 0), 0u) << error;
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  EXPECT_FALSE(rg::testing::temp_file_left(target));
  fs::remove_all(dir);
}

TEST(AtomicFile, UncommittedFileLeavesTheOldOneAndNoTemporaryFile) {
  const fs::path dir = empty_dir("abandon");
  const std::string path = (dir / "a.txt").string();
  write_file_atomically(path, "old");
  {
    AtomicFile file(path);
    std::fputs("half of the ne", file.open());
    EXPECT_TRUE(fs::exists(file.temp_path()));
  }  // an exception on the way, say
  EXPECT_EQ(slurp(path), "old");
  EXPECT_FALSE(rg::testing::temp_file_left(path));
  fs::remove_all(dir);
}

TEST(AtomicFile, CommitsAFileAnotherWriterFilledByName) {
  const fs::path dir = empty_dir("by_name");
  const std::string path = (dir / "video.mp4").string();
  AtomicFile file(path);
  std::ofstream(file.temp_path(), std::ios::binary) << "frames";
  EXPECT_FALSE(fs::exists(path));
  file.commit();
  EXPECT_EQ(slurp(path), "frames");
  EXPECT_FALSE(fs::exists(file.temp_path()));
  EXPECT_THROW(file.commit(), std::runtime_error);
  fs::remove_all(dir);
}

TEST(AtomicFile, CommitWithoutAnyWriteNamesTheFile) {
  const fs::path dir = empty_dir("nothing");
  const std::string path = (dir / "a.txt").string();
  AtomicFile file(path);
  const std::string error = error_of([&] { file.commit(); });
  EXPECT_EQ(error.rfind(path + ": cannot write " + path + ".tmp" + std::to_string(::getpid()), 0),
            0u)
      << error;
  EXPECT_FALSE(fs::exists(path));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rg
