#pragma once
// Files that appear whole or not at all: written to PATH.tmp<pid> in the same directory (so the
// rename stays on one file system), flushed to disk, then renamed over PATH. A reader, or a study
// that resumes after a kill, sees the old file or the new one, never a part of one. Every error is
// a IoError (core/error.h) that names the file, and leaves no temporary file behind.

#include <cstdio>
#include <string>

namespace rg {

// PATH.tmp while it is written; commit() puts it in place. Destroyed without commit() (an
// exception, a failed encoder), it removes PATH.tmp.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  // The name to write to: for writers that open the file themselves (ffmpeg).
  const std::string& temp_path() const { return temp_; }
  // Opens temp_path() for writing, for writers that take a FILE* (libpng).
  std::FILE* open();
  // Closes the stream of open(), flushes the temporary file to disk and renames it over path().
  void commit();
  // Removes the temporary file now; a later commit() is an error.
  void discard();

 private:
  [[noreturn]] void fail(const std::string& what, int error);

  std::string path_, temp_;
  std::FILE* file_ = nullptr;
  bool finished_ = false;
};

// `content` as the whole of `path`, through an AtomicFile.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace rg
