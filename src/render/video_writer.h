#pragma once
// H.264 MP4 from raw RGB frames piped to Debian's ffmpeg (libx264, yuv420p, +faststart). The
// file is written atomically (core/atomic_file.h): close() puts it in place, so a killed run
// leaves no truncated video.

#include <sys/types.h>

#include <string>
#include <vector>

#include "core/atomic_file.h"

namespace rg {

class VideoWriter {
 public:
  // Starts ffmpeg. Throws ConfigError for an odd size (yuv420p needs even sides), a bad frame
  // rate or a missing ffmpeg.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();  // without close(): stops ffmpeg and removes the partial file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame of 3 * width * height bytes, rows bottom-up as MuJoCo reads them (ffmpeg flips).
  // Throws std::runtime_error if ffmpeg has gone.
  void write(const unsigned char* rgb_bottom_up);
  // Finishes the file; throws std::runtime_error if ffmpeg failed.
  void close();

  int frames() const { return frames_; }
  const std::string& path() const { return output_.path(); }

 private:
  bool stop();  // closes the pipe and waits; true when ffmpeg succeeded
  void spawn_ffmpeg(std::vector<std::string> args);  // its stdin is pipe_

  AtomicFile output_;  // ffmpeg writes its temp_path()
  int width_, height_;
  int frames_ = 0;
  int pipe_ = -1;
  pid_t pid_ = -1;
};

}  // namespace rg
