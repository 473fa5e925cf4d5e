#include "core/dir_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <utility>

#include "core/error.h"

namespace rg {
namespace {

using Inode = std::pair<dev_t, ino_t>;

// the process's command line, NULs as spaces, short
std::string command_of(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!cmd.empty() && cmd.back() == '\0') cmd.pop_back();
  for (char& c : cmd) c = c == '\0' ? ' ' : c;
  return printable(cmd, 120);
}

// The pid holding a flock on `id`, from /proc/locks ("1: FLOCK ADVISORY WRITE 123 08:01:456 0
// EOF", the device in hex); 0 when not found (another pid namespace).
long lock_holder(const struct stat& st) {
  std::ifstream in("/proc/locks");
  char want[64];
  std::snprintf(want, sizeof want, "%02x:%02x:%lu", major(st.st_dev), minor(st.st_dev),
                static_cast<unsigned long>(st.st_ino));
  std::string inode = ":";
  inode += std::to_string(static_cast<unsigned long>(st.st_ino));
  long by_inode = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream f(line);
    std::string n, kind, mode, rw, id;
    long pid = 0;
    if (!(f >> n >> kind) || kind != "FLOCK") continue;
    if (!(f >> mode >> rw >> pid >> id)) continue;
    if (id == want) return pid;
    // an overlay file system reports its own device: fall back on the inode
    if (id.size() > inode.size() && id.compare(id.size() - inode.size(), inode.size(), inode) == 0)
      by_inode = pid;
  }
  return by_inode;
}

}  // namespace

void lock_results_dir(const std::string& dir, const std::string& flag) {
  static std::mutex mutex;
  static std::set<Inode> held;  // the descriptors stay open (and locked) until the process ends
  std::lock_guard<std::mutex> guard(mutex);
  // O_CLOEXEC: a child (ffmpeg) must not inherit, and so outlive us with, the lock
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    throw IoError(flag + " " + printable(dir, 200) +
                  ": cannot open the directory to lock it: " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || held.count({st.st_dev, st.st_ino})) {
    ::close(fd);
    return;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error != EWOULDBLOCK) {
      throw IoError(flag + " " + printable(dir, 200) + ": cannot lock: " + std::strerror(error));
    }
    const long pid = lock_holder(st);
    const std::string who = pid > 0
                                ? "process " + std::to_string(pid) + " (" + command_of(pid) + ")"
                                : "another process";
    throw ConfigError(flag + " " + printable(dir, 200) + ": " + who +
                      " is writing to this directory; fix: wait for it to finish, or give "
                      "another " +
                      flag);
  }
  held.insert({st.st_dev, st.st_ino});
}

}  // namespace rg
