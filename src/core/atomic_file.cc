#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.h"

namespace rg {
namespace {

// fsync of a file someone else wrote (and closed) by name
bool sync_by_name(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

// the usual cause of a failed create, said as its fix
std::string reason(const std::string& path, int error) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (error == ENOENT && !parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    return "directory " + parent.string() + " does not exist; create it";
  }
  return std::strerror(error);
}

}  // namespace

// the pid in the temporary name: two processes writing one output never share it
AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temp_(path_ + ".tmp" + std::to_string(::getpid())) {}

AtomicFile::~AtomicFile() {
  if (!finished_) discard();
}

std::FILE* AtomicFile::open() {
  if (file_ == nullptr) {
    file_ = std::fopen(temp_.c_str(), "wb");
    if (file_ == nullptr) fail("cannot create " + temp_, errno);
  }
  return file_;
}

void AtomicFile::commit() {
  if (finished_) throw IoError(path_ + ": written twice or after a discard");
  if (file_ != nullptr) {
    // ferror: a short write through the stream shows here, not only in fflush
    bool ok = std::fflush(file_) == 0 && std::ferror(file_) == 0;
    ok = ::fsync(fileno(file_)) == 0 && ok;
    const int error = errno;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok || !closed) fail("cannot write " + temp_, ok ? errno : error);
  } else if (!sync_by_name(temp_)) {
    fail("cannot write " + temp_, errno);
  }
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) fail("rename from " + temp_ + " failed", ec.value());
  finished_ = true;
}

void AtomicFile::discard() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
  std::error_code ignored;
  std::filesystem::remove(temp_, ignored);
  finished_ = true;
}

void AtomicFile::fail(const std::string& what, int error) {
  discard();
  throw IoError(path_ + ": " + what + ": " + reason(temp_, error));
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  if (std::fwrite(content.data(), 1, content.size(), file.open()) != content.size()) {
    const int error = errno;
    file.discard();
    throw IoError(path + ": cannot write " + file.temp_path() + ": " + std::strerror(error));
  }
  file.commit();
}

}  // namespace rg
