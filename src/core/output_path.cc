#include "core/output_path.h"

#include <linux/magic.h>
#include <sys/stat.h>
#include <sys/statfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& flag, const std::string& path, const std::string& why,
                         const std::string& fix) {
  throw ConfigError(flag + " " + printable(path, 200) + ": " + why + "; fix: " + fix);
}

// stat() that follows links; ELOOP is a symlink loop, ENOENT a path still to be created.
int stat_errno(const std::string& path, struct stat& st) {
  return ::stat(path.c_str(), &st) == 0 ? 0 : errno;
}

void check_ancestor(const std::string& path, const std::string& flag) {
  fs::path p = fs::path(path).lexically_normal();
  if (p.is_relative()) p = fs::path(".") / p;
  // the nearest part of the path that exists must be a directory we may write into
  for (fs::path a = p.parent_path(); !a.empty(); a = a.parent_path()) {
    struct stat st {};
    const int e = stat_errno(a.string(), st);
    if (e == ENOENT) {
      if (a == a.parent_path()) break;
      continue;
    }
    if (e != 0) refuse(flag, path, a.string() + ": " + std::strerror(e), "give another path");
    if (!S_ISDIR(st.st_mode)) {
      refuse(flag, path, a.string() + " is not a directory", "give another path");
    }
    struct statfs fsinfo {};
    if (::statfs(a.c_str(), &fsinfo) == 0 &&
        (fsinfo.f_type == PROC_SUPER_MAGIC || fsinfo.f_type == SYSFS_MAGIC)) {
      refuse(flag, path, "lies on /proc or /sys", "give a path on an ordinary filesystem");
    }
    if (::access(a.c_str(), W_OK | X_OK) != 0) {
      refuse(flag, path, a.string() + " is not writable", "give a writable path");
    }
    return;
  }
}

}  // namespace

void check_output_dir(const std::string& path, const std::string& flag) {
  if (path.empty()) refuse(flag, "''", "empty path", "give a directory, e.g. " + flag + " out");
  struct stat st {};
  const int e = stat_errno(path, st);
  if (e == 0 && !S_ISDIR(st.st_mode)) {
    refuse(flag, path, "exists and is not a directory", "give a directory path");
  }
  if (e != 0 && e != ENOENT) refuse(flag, path, std::strerror(e), "give another path");
  if (e == 0) {
    struct statfs fsinfo {};
    if (::statfs(path.c_str(), &fsinfo) == 0 &&
        (fsinfo.f_type == PROC_SUPER_MAGIC || fsinfo.f_type == SYSFS_MAGIC)) {
      refuse(flag, path, "lies on /proc or /sys", "give a path on an ordinary filesystem");
    }
    if (::access(path.c_str(), W_OK | X_OK) != 0) {
      refuse(flag, path, "is not writable", "give a writable directory");
    }
    return;
  }
  check_ancestor(path, flag);
}

void check_output_file(const std::string& path, const std::string& flag) {
  if (path.empty()) refuse(flag, "''", "empty path", "give a file name");
  struct stat st {};
  const int e = stat_errno(path, st);
  if (e == 0 && S_ISDIR(st.st_mode)) {
    refuse(flag, path, "is a directory", "give a file name, e.g. " + path + "/out.mp4");
  }
  if (e == 0 && !S_ISREG(st.st_mode)) {
    refuse(flag, path, "exists and is not a regular file", "give another file name");
  }
  if (e != 0 && e != ENOENT) refuse(flag, path, std::strerror(e), "give another path");
  check_ancestor(path, flag);
}

}  // namespace rg
