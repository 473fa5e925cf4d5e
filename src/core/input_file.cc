#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace rg {

std::string read_input_file(const std::string& path, const std::string& what, bool allow_empty) {
  const std::string name = what + " " + printable(path, 200);
  if (path.empty()) throw ConfigError(what + ": empty path; fix: give a file");
  // O_NONBLOCK: opening a FIFO must not wait for a writer before it can be refused
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw ConfigError(name + ": cannot open (" + std::strerror(errno) + "); fix: check the path");
  }
  struct stat st {};
  std::string why;
  if (::fstat(fd, &st) != 0) {
    why = std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    why = "is a directory";
  } else if (!S_ISREG(st.st_mode)) {
    why = "is not a regular file (a device, FIFO or socket)";
  } else if (static_cast<std::size_t>(st.st_size) > kMaxInputBytes) {
    why = "is larger than the 16 MiB limit";
  } else if (st.st_size == 0 && !allow_empty) {
    why = "is empty";
  }
  std::string text;
  if (why.empty()) {
    text.resize(static_cast<std::size_t>(st.st_size));
    std::size_t got = 0;
    while (got < text.size()) {
      const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
    text.resize(got);  // a file that shrank while read
  }
  ::close(fd);
  if (!why.empty()) throw ConfigError(name + ": " + why + "; fix: give a regular file");
  return text;
}

}  // namespace rg
